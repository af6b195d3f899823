// Arbitrary-precision (MPFR) value iteration: the independent reference that users of
// the paper expect, with a certified stopping rule.
#pragma once
#include "ttql/core/rational.hpp"

#include <vector>

#include "ttql/core/interval.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

struct ValueIterationResult {
  std::vector<RatInterval> q;  // rigorous enclosure of Q*: q_k +- radius
  Rational radius;            // >= ||q_k - Q*||_inf, from the exact residual of q_k
  int iterations = 0;
  bool width_reached = false;  // 2 * radius <= the requested width
};

// Runs Q_{k+1} = T Q_k from Q_0 = 0 with `precision_bits`-bit MPFR arithmetic (round to
// nearest). When the iterates look converged it certifies the current Q_k: the exact
// rational residual eps = ||T Q_k - Q_k|| (Q_k is dyadic, so exact) gives
// ||Q_k - Q*|| <= eps / (1 - gamma). Stops once 2 * radius <= max_width, or after
// max_iterations (then width_reached is false and the enclosure is still rigorous).
ValueIterationResult value_iteration_mpfr(const Mdp& m, unsigned precision_bits, const Rational& max_width,
                                          int max_iterations);

// The iteration count k after which that stopping rule is met, from gamma, the reward range
// and the width, before running: from Q_0 = 0, ||T Q_k - Q_k|| <= gamma^k ||T 0 - 0|| =
// gamma^k ||r||, so 2 radius_k <= 2 gamma^k ||r|| / (1 - gamma) <= max_width once
//   k >= ln(max_width (1 - gamma) / (2 ||r||)) / ln gamma.
// Rounding leaves a residual of about (L + 2) 2^-precision ||r|| / (1 - gamma) (L the longest
// row); a width below that cannot be met, and k is then the count that reaches that floor.
// 1 if ||r|| = 0 or gamma = 0 (Q_1 = r exactly); saturates at 2^62.
std::uint64_t value_iteration_iterations_needed(const Mdp& m, unsigned precision_bits, const Rational& max_width);

}  // namespace ttql
