#include "ttql/pipeline/reference_checks.hpp"

#include <algorithm>
#include <chrono>

#include "ttql/core/errors.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/solve/value_iteration.hpp"

namespace ttql {
namespace {

// Runs the reference on one MDP for at most max_iterations and checks it against the certified Q*.
ReferenceCheck reference_check(const CubeMdp& s, const CertifyOptions& o, const std::string& role, int max_iterations) {
  const ValueIterationResult vi = value_iteration_reference(s.mdp, o.vi_precision, o.vi_width, max_iterations);
  check_reference_agrees(vi, s.cert, s.mdp.actions, role);
  return ReferenceCheck{vi.method(), vi.precision_bits, vi.iterations, vi.radius, vi.width_reached};
}

}  // namespace

void check_reference_agrees(const ValueIterationResult& vi, const QStarCertificate& cert, std::size_t actions,
                            const std::string& role) {
  TTQL_EXPECT(vi.iterate.size() == cert.size() && actions > 0, "the reference and the certificate are of one MDP");
  // The reference encloses Q* in Q_k + [lower, upper]: it contains x iff x - Q_k is in
  // [lower, upper], and meets q_hat +- radius iff q_hat - Q_k is in [lower - radius, upper + radius].
  const Rational low = cert.exact_q ? vi.lower : vi.lower - cert.radius, high = cert.exact_q ? vi.upper : vi.upper + cert.radius;
  Rational q, offset;  // reused: no allocation per entry
  for (std::size_t i = 0; i < vi.iterate.size(); ++i) {
    if (cert.exact_q) mpq_sub(offset.backend().data(), (*cert.exact_q)[i].backend().data(), vi.iterate[i].backend().data());
    else {
      cert.q_hat(i, q);
      mpq_sub(offset.backend().data(), q.backend().data(), vi.iterate[i].backend().data());
    }
    if (offset < low || offset > high)
      throw ConsistencyError("the reference value iteration disagrees with the certified Q* of the " + role +
                             " at (s,a) = (" + std::to_string(i / actions) + "," + std::to_string(i % actions) + ")");
  }
}

std::vector<std::optional<ReferenceCheck>> reference_checks(const CornerCube& cube, const CertifyOptions& options,
                                                           std::vector<SkippedCheck>& skipped,
                                   std::ostream* progress) {
  using clock = std::chrono::steady_clock;
  const std::size_t src = cube.source, tgt = cube.target;
  auto role = [&](std::size_t j) { return j == src ? "source" : "target"; };
  std::vector<std::size_t> targets;
  std::vector<int> cap;
  for (std::size_t j : src == tgt ? std::vector<std::size_t>{src} : std::vector<std::size_t>{src, tgt}) {
    const std::uint64_t needed = value_iteration_iterations_needed(cube.distinct[j].mdp, options.vi_precision, options.vi_width);
    if (progress)
      *progress << "ttql-certify: the reference value iteration for " << role(j) << " needs at most about " << needed << " iterations (budget "
                << options.vi_budget << ")\n";
    if (needed > options.vi_budget) {
      skipped.push_back(SkippedCheck{std::string("value-iteration reference of the ") + role(j),
                                     "its stopping rule needs at most about " + std::to_string(needed) +
                                            " iterations (gamma, ||r|| and --vi-width), above --vi-budget " +
                                            std::to_string(options.vi_budget)});
      continue;
    }
    targets.push_back(j);
    // a margin past the prediction for the checks every 10 iterations and rounding
    cap.push_back(static_cast<int>(std::min<std::uint64_t>({options.vi_budget, needed + needed / 10 + 20, 1u << 30})));
  }
  std::vector<std::optional<ReferenceCheck>> references(cube.distinct.size());
  std::vector<double> ms(targets.size());
  parallel_for(targets.size(), default_workers(), [&](std::size_t k) {
    const std::size_t j = targets[k];
    const auto t0 = clock::now();
    references[j] = reference_check(cube.distinct[j], options, role(j), cap[k]);
    ms[k] = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  });
  if (progress)
    for (std::size_t k = 0; k < targets.size(); ++k)
      *progress << "ttql-certify: the reference value iteration agrees for " << role(targets[k]) << " ("
                << references[targets[k]]->iterations << " iterations, " << references[targets[k]]->method << ", " << static_cast<long>(ms[k]) << " ms)\n";
  return references;
}

}  // namespace ttql
