// Rigorous Bellman residuals of floating-point Q-functions, with outward rounding.
#pragma once
#include <cstddef>
#include <vector>

#include "ttql/mdp/mdp.hpp"
#include "ttql/solve/double_model.hpp"

namespace ttql {

// The MDP's data rounded outward to doubles: every exact value x has lo <= x <= hi, where
// the rewards are those of the MDP times 2^-reward_scale (an exact change of units: Q* and
// every Bellman residual scale by the same power of two). The upper bounds are held as the
// proposer's model, so that one pass over the rationals serves both: upper.P holds p_hi
// (with the next states), upper.reward reward_hi, and upper.gamma is gamma_hi, or gamma_lo
// when gamma_hi is 1 (any values near the exact data serve the proposer).
struct OutwardModel {
  DoubleModel upper;
  double gamma_lo = 0, gamma_hi = 0;
  std::vector<double> reward_lo;  // size S*A
  std::vector<double> p_lo;       // aligned with upper.P's stored values; >= 0
  long reward_scale = 0;
};
OutwardModel to_outward_model(const Mdp& m, long reward_scale = 0);

// An upper bound, rigorous for the exact MDP behind `model`, on
// ||T q - q||_inf = max_{s,a} |r(s,a) + gamma sum_s' P(s,a,s') max_a' q(s',a') - q(s,a)|,
// where q holds exact doubles. One pass over the nonzeros, under upward rounding.
// Precondition: q.size() == S*A. Throws std::domain_error if q has a non-finite entry.
double residual_upper_bound(const OutwardModel& model, const std::vector<double>& q);

}  // namespace ttql
