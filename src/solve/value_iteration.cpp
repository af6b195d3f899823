#include "ttql/solve/value_iteration.hpp"

#include <algorithm>
#include <cmath>

#include "ttql/core/errors.hpp"
#include "ttql/core/rounding.hpp"
#include "ttql/solve/reference_residual.hpp"
#include "ttql/solve/value_iteration_sweeps.hpp"

namespace ttql {
namespace {

// Sweeps between two exact residual ranges while the iterates look converged, and the double sweeps
// without a new smallest change span after which rounding, not the contraction, sets it.
constexpr int kCheckSpacing = 10;
constexpr int kStallSweeps = 20;

// Certifies iterates by their exact residual range: if a <= T q - q <= b entrywise, then
// q + a / (1 - gamma) <= Q* <= q + b / (1 - gamma) (docs/method.md, "The reference").
class ExactCertifier {
 public:
  ExactCertifier(const Mdp& m, const Rational& max_width) : rows_(m), one_minus_gamma_(1 - m.gamma), max_width_(max_width) {}
  // Records q's enclosure in `result`; returns whether it meets the width.
  bool certify(std::vector<Rational> q, ValueIterationResult& result) const {
    const ResidualRange range = rows_.residual_range(q);
    result.lower = range.lowest / one_minus_gamma_;
    result.upper = range.highest / one_minus_gamma_;
    result.radius = (result.upper - result.lower) / 2;
    result.width_reached = 2 * result.radius <= max_width_;
    result.iterate = std::move(q);
    return result.width_reached;
  }

 private:
  ExactResidualRows rows_;
  Rational one_minus_gamma_, max_width_;
};

std::vector<Rational> exactly(const std::vector<double>& q) {
  std::vector<Rational> out;
  out.reserve(q.size());
  for (double x : q) out.emplace_back(x);  // a double is a dyadic rational: exact
  return out;
}

// The double phase: sweeps until the width is certified (true), or the changes stall or the
// budget ends (false; the last certified iterate is in `result`, or none if it went non-finite).
// "change" is the span of v_k - v_{k-1} (DoubleSweeps::sweep). From Q_0 = 0 the first sweep's
// change is 0 (v_0 = v_-1 = 0): no measurement, except at gamma = 0, where Q_1 = r = Q*.
bool double_phase(DoubleSweeps& sweeps, const ExactCertifier& certifier, double threshold, bool gamma_is_zero,
                  int max_iterations, ValueIterationResult& result) {
  double smallest = HUGE_VAL;
  int smallest_at = 1, last_check = -kCheckSpacing;
  for (int k = 1; k <= max_iterations; ++k) {
    const double change = sweeps.sweep();
    result.iterations = k;
    if (!std::isfinite(change)) return false;
    if (k == 1 && !gamma_is_zero && k < max_iterations) continue;
    if (change < smallest) {
      smallest = change;
      smallest_at = k;
    }
    const bool stalled = k - smallest_at >= kStallSweeps;
    const bool looks_done = change <= threshold && k - last_check >= kCheckSpacing;
    if (!stalled && !looks_done && k < max_iterations) continue;
    last_check = k;
    if (certifier.certify(exactly(sweeps.q()), result)) return true;
    if (stalled) return false;
  }
  return false;
}

}  // namespace

std::string ValueIterationResult::method() const {
  if (mpfr_iterations == 0) return "double-value-iteration";
  return mpfr_iterations == iterations ? "mpfr-value-iteration" : "double-then-mpfr-value-iteration";
}

ValueIterationResult value_iteration_reference(const Mdp& m, unsigned mpfr_bits, const Rational& max_width,
                                               int max_iterations) {
  TTQL_EXPECT(max_iterations >= 1, "at least one sweep");
  const ExactCertifier certifier(m, max_width);
  // Looks converged once the span of v_k - v_{k-1} is at most width (1 - gamma) / (2 gamma^2):
  // in exact arithmetic the next iterate's residual range is then at most gamma^2 times that
  // span, half what the width allows.
  const Rational threshold = m.gamma == 0 ? Rational(0) : max_width * (1 - m.gamma) / (2 * m.gamma * m.gamma);
  ValueIterationResult result;
  result.precision_bits = 53;
  DoubleSweeps doubles(m);
  bool start_from_doubles = false;
  if (doubles.usable()) {
    if (double_phase(doubles, certifier, to_double_nearest(threshold), m.gamma == 0, max_iterations, result)) return result;
    // from the last double iterate when it is finite (an overflow ends the phase early)
    start_from_doubles = std::all_of(doubles.q().begin(), doubles.q().end(), [](double x) { return std::isfinite(x); });
    if (result.iterations >= max_iterations && start_from_doubles) return result;
  }
  // The MPFR phase, from the double iterate (or from 0 if doubles could not hold the iterates).
  const int done = start_from_doubles ? result.iterations : 0;
  MpfrSweeps precise(m, mpfr_bits);
  if (start_from_doubles) precise.start_from(doubles.q());
  result.precision_bits = mpfr_bits;
  int last_check = -kCheckSpacing;
  for (int k = 1; done + k <= max_iterations; ++k) {
    const bool looks_done = precise.sweep_and_compare(threshold) && (k > 1 || start_from_doubles || m.gamma == 0);
    result.iterations = done + k;
    result.mpfr_iterations = k;
    if ((!looks_done || k - last_check < kCheckSpacing) && done + k < max_iterations) continue;
    last_check = k;
    if (certifier.certify(precise.exact_q(), result)) break;
  }
  return result;
}

std::uint64_t value_iteration_iterations_needed(const Mdp& m, unsigned precision, const Rational& max_width) {
  using Number = boost::multiprecision::mpfr_float;  // a heuristic count: any precision serves
  const Rational r = reward_sup_norm(m);
  if (r == 0 || m.gamma == 0) return 1;
  std::size_t longest = 0;
  for (const auto& row : m.rows) longest = std::max(longest, row.size());
  // The residual to reach, in units of ||r||: width (1 - gamma) / 2, or the rounding floor
  // (L + 2) 2^-p / (1 - gamma), whichever is larger; then k = ln(target) / ln gamma.
  const Rational one_minus_gamma_q = 1 - m.gamma, width_target_q = max_width * one_minus_gamma_q / 2 / r;
  Number one_minus_gamma, target;
  one_minus_gamma.backend() = one_minus_gamma_q.backend().data();
  target.backend() = width_target_q.backend().data();
  Number floor = ldexp(Number(longest + 2), -static_cast<int>(std::min(precision, 1u << 30))) / one_minus_gamma;
  if (floor > target) target = floor;
  if (target >= 1) return 1;
  // ln gamma through log1p, accurate for gamma near 1; both logarithms are negative
  const Number needed = ceil(log(target) / log1p(-one_minus_gamma));
  if (needed >= ldexp(Number(1), 62)) return std::uint64_t{1} << 62;
  return std::max<std::uint64_t>(1, needed.convert_to<std::uint64_t>());
}

}  // namespace ttql
