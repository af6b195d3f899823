// Side-by-side timings of the Q* solvers on the two benchmark MDPs:
// dense |S| = |A| = 50 (every row has 50 successors) and sparse |S| = 10^5, |A| = 4 with
// 8 successors per row. Prints a Markdown table; docs/benchmarks.md records the results.
// Usage: bench-solvers [--quick]   (--quick: sparse |S| = 10^4, for a smoke run)
//        bench-solvers --exact-scaling [MAX_STATES]: exact mode (certify_qstar) on the source
//        of ttql-gen-pair --differ P --actions 4, dense and with 8 successors, at 50, 100,
//        200, 500, 1000 states (up to MAX_STATES), in CPU seconds (the machine is shared).
#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <random>

#include "cpu_time.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/mdp/random_mdp.hpp"
#include "ttql/solve/double_solver.hpp"
#include "ttql/solve/residual.hpp"
#include "ttql/solve/exact_solver.hpp"
#include "ttql/solve/qstar.hpp"
#include "ttql/solve/value_iteration.hpp"

using namespace ttql;
using ttql::timing::cpu_seconds;

namespace {

// Random MDP with probabilities that are multiples of 1/1000 (decimal input, as users write).
Mdp random_mdp(std::uint64_t seed, std::size_t S, std::size_t A, std::size_t successors, const Rational& gamma) {
  std::mt19937_64 rng(seed);
  Mdp m;
  m.states = S;
  m.actions = A;
  m.gamma = gamma;
  for (std::size_t i = 0; i < S * A; ++i) {
    canonicalize(m.reward.emplace_back(static_cast<long>(rng() % 1001), 1000));
    std::vector<std::size_t> next;
    if (successors >= S) {
      for (std::size_t s = 0; s < S; ++s) next.push_back(s);
    } else {
      while (next.size() < successors) {
        std::size_t s = rng() % S;
        if (std::find(next.begin(), next.end(), s) == next.end()) next.push_back(s);
      }
      std::sort(next.begin(), next.end());
    }
    std::vector<long> units(next.size(), 1);  // each successor gets >= 1/1000
    for (long left = 1000 - static_cast<long>(next.size()); left > 0; --left) ++units[rng() % next.size()];
    std::vector<Transition> row;
    for (std::size_t k = 0; k < next.size(); ++k) {
      Rational p(units[k], 1000);
      canonicalize(p);
      row.push_back(Transition{next[k], p});
    }
    m.rows.push_back(std::move(row));
  }
  return m;
}

std::string scientific(double x) {
  std::ostringstream o;
  o << std::scientific << std::setprecision(2) << x;
  return o.str();
}

double seconds(const std::function<void()>& f, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void row(const std::string& mdp, const std::string& method, double s, double baseline, const std::string& note) {
  std::cout << "| " << mdp << " | " << method << " | " << s << " | " << (baseline > 0 ? s / baseline : 0) << " | "
            << note << " |\n";
}

void bench(const std::string& label, const Mdp& m, bool exact, int repeats) {
  std::cerr << "bench: " << label << "\n";
  const DoubleModel prebuilt = to_double_model(m);
  const double solve_only = seconds([&] { policy_iteration_double(prebuilt); }, repeats);
  row(label, "double policy iteration, model prebuilt (solve only)", solve_only, 0, "no bound");
  const double plain = seconds([&] { policy_iteration_double(to_double_model(m)); }, repeats);
  row(label, "double policy iteration incl. reading the rationals (baseline)", plain, plain, "no bound");
  const OutwardModel outward = to_outward_model(m);
  DoubleSolution sol = policy_iteration_double(prebuilt);
  std::vector<double> q(sol.q.data(), sol.q.data() + sol.q.size());
  const double backup = seconds([&] { residual_upper_bound(outward, q); }, repeats);
  row(label, "one outward-rounded backup alone", backup, plain, "the certification step");
  if (exact) {
    double e = seconds([&] { certify_qstar(m, SolveMode::exact); }, repeats);
    row(label, "exact mode (double PI + exact FLINT solve + exact check)", e, plain, "Q* exactly");
  } else {
    row(label, "exact mode", 0, 0, "not run: dense exact elimination is infeasible at this size");
  }
  QStarCertificate c;
  double enc = seconds([&] { c = certify_qstar(m, SolveMode::enclose); }, repeats);
  row(label, "enclosure mode (double PI + outward-rounded backup)", enc, plain,
      "radius " + scientific(c.radius.convert_to<double>()));
  ValueIterationResult vi;
  double v = seconds([&] { vi = value_iteration_reference(m, 113, Rational(1, 1000000), 1000000); }, 1);
  row(label, "reference value iteration (doubles, then 113-bit MPFR if needed), width 1e-6", v, plain,
      std::to_string(vi.iterations) + " iterations, " + vi.method());
}

// The source of ttql-gen-pair --differ P (rows (1 - d) P + d Q, d = 1/20), dense or sparse.
Mdp generated_source(std::size_t states, std::size_t successors) {
  RandomPairSpec spec{3, states, 4, Rational(9, 10), "P", Rational(1, 20), "bench", successors};
  if (successors == 0) return random_pair(spec).source;
  std::ostringstream doc;
  write_random_pair(doc, spec);
  return read_mdp_pair(doc.str(), ParseOptions{}).source;
}

void exact_scaling(std::size_t max_states) {
  std::cout << "| states x actions | rows | exact Q* (CPU s) | exact evaluations | witness |\n|---|---|---|---|---|\n";
  for (std::size_t n : {50, 100, 200, 500, 1000}) {
    if (n > max_states) break;
    for (std::size_t k : {std::size_t{0}, std::size_t{8}}) {
      std::cerr << "bench: exact " << n << "x4, " << k << " successors\n";
      const Mdp m = generated_source(n, k);
      const double t0 = cpu_seconds();
      const QStarCertificate c = certify_qstar(m, SolveMode::exact);
      const double t = cpu_seconds() - t0;
      std::cout << "| " << n << " x 4 | " << (k == 0 ? "dense" : "8 successors") << " | " << t << " | "
                << c.exact_evaluations << " | " << (c.exact_witness() ? "exact" : "rounded") << " |" << std::endl;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--exact-scaling") == 0) {
    exact_scaling(argc > 2 ? std::stoul(argv[2]) : 1000);
    return 0;
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::cout << "| MDP | method | seconds | x double PI | note |\n|---|---|---|---|---|\n";
  bench("dense 50x50, 50 successors, gamma 0.9", random_mdp(1, 50, 50, 50, Rational(9, 10)), true, 3);
  const std::size_t S = quick ? 10000 : 100000;
  bench("sparse " + std::to_string(S) + "x4, 8 successors, gamma 0.9", random_mdp(2, S, 4, 8, Rational(9, 10)), false,
        quick ? 1 : 3);
  return 0;
}
