// The reference value iteration: the independent comparison for the certified Q*, with a
// certified stopping rule. It iterates in doubles while they suffice and continues in MPFR
// (Boost.Multiprecision's mpfr_float) from the double iterate where they do not.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ttql/core/interval.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

struct ValueIterationResult {
  // The certified iterate Q_k (dyadic: doubles or MPFR numbers, exactly) and the range of
  // Q* - Q_k: lower <= Q*(s,a) - Q_k(s,a) <= upper at every (s, a), from the exact range
  // [a, b] of T Q_k - Q_k as [a, b] / (1 - gamma).
  std::vector<Rational> iterate;
  Rational lower, upper;
  Rational radius;             // (upper - lower) / 2: the enclosure is a centre +- radius
  int iterations = 0;          // sweeps in all, doubles and MPFR
  int mpfr_iterations = 0;     // of them in MPFR (0: doubles reached the width)
  unsigned precision_bits = 0;  // of the certified iterate: 53 (double) or the MPFR precision
  bool width_reached = false;   // 2 * radius <= the requested width
  // "double-value-iteration", "double-then-mpfr-value-iteration" or "mpfr-value-iteration"
  // (doubles unusable: data or iterates beyond double range, gamma rounding to 1)
  std::string method() const;
  // The enclosure [Q_k + lower, Q_k + upper] of Q*(s, a), i = s*A + a.
  RatInterval enclosure(std::size_t i) const { return {iterate[i] + lower, iterate[i] + upper}; }
};

// Runs Q_{k+1} = T Q_k (Jacobi sweeps) from Q_0 = 0, at most max_iterations sweeps in all:
// first in doubles; when the double sweeps stop shrinking (rounding has taken over) without
// meeting the width, in `mpfr_bits`-bit MPFR from the double iterate. When the iterates look
// converged it certifies the current Q_k: Q_k is dyadic, so the exact range [a, b] of
// T Q_k - Q_k (ExactResidualRows) gives Q_k + a / (1 - gamma) <= Q* <= Q_k + b / (1 - gamma),
// whatever the rounding of the sweeps. Stops once 2 * radius = (b - a) / (1 - gamma) <= max_width,
// or after max_iterations (then width_reached is false and the enclosure is still rigorous).
// Precondition: max_iterations >= 1, mpfr_bits >= 2.
ValueIterationResult value_iteration_reference(const Mdp& m, unsigned mpfr_bits, const Rational& max_width,
                                               int max_iterations);

// An iteration count k after which that stopping rule is met, from gamma, the reward range
// and the width, before running: from Q_0 = 0, ||T Q_k - Q_k|| <= gamma^k ||T 0 - 0|| =
// gamma^k ||r||, so 2 radius_k <= 2 ||T Q_k - Q_k|| / (1 - gamma) <= 2 gamma^k ||r|| / (1 - gamma)
// <= max_width once
//   k >= ln(max_width (1 - gamma) / (2 ||r||)) / ln gamma.
// Rounding leaves a residual of about (L + 2) 2^-precision ||r|| / (1 - gamma) (L the longest
// row); a width below that cannot be met, and k is then the count that reaches that floor.
// 1 if ||r|| = 0 or gamma = 0 (Q_1 = r exactly); saturates at 2^62.
std::uint64_t value_iteration_iterations_needed(const Mdp& m, unsigned precision_bits, const Rational& max_width);

}  // namespace ttql
