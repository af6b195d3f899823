// Rigorous Bellman residuals of floating-point Q-functions, with outward rounding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ttql/core/outward_double.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/solve/double_model.hpp"

namespace ttql {

// The MDP's data rounded outward to doubles: every exact value x has lo <= x <= hi, where
// the rewards are those of the MDP times 2^-reward_scale (an exact change of units: Q* and
// every Bellman residual scale by the same power of two). The upper bounds are held as the
// proposer's model, so that one pass over the rationals serves both: upper.P holds p_hi
// (with the next states), upper.reward reward_hi, and upper.gamma is gamma_hi, or gamma_lo
// when gamma_hi is 1 (any values near the exact data serve the proposer).
// The lower bound of the k-th stored probability is p_lo(k): p_hi itself where p_hi is exact,
// else p_hi's lower neighbour, which is then the probability rounded down. One bit per
// probability instead of a second array of doubles: at 10^6 states that array was 256 MB of
// fresh memory, most of what made this model dearer to build than the nearest-double one.
struct OutwardModel {
  DoubleModel upper;
  double gamma_lo = 0, gamma_hi = 0;
  std::vector<double> reward_lo;           // size S*A
  std::vector<std::uint64_t> p_inexact;    // bit k % 64 of word k / 64: stored value k is inexact
  long reward_scale = 0;

  double p_lo(std::size_t k) const { return probability_lower(upper.P.valuePtr(), p_inexact.data(), k); }
};
OutwardModel to_outward_model(const Mdp& m, long reward_scale = 0);

// An upper bound, rigorous for the exact MDP behind `model`, on
// ||T q - q||_inf = max_{s,a} |r(s,a) + gamma sum_s' P(s,a,s') max_a' q(s',a') - q(s,a)|,
// where q holds exact doubles. One pass over the nonzeros, under upward rounding.
// Precondition: q.size() == S*A. Throws std::domain_error if q has a non-finite entry.
double residual_upper_bound(const OutwardModel& model, const std::vector<double>& q);

}  // namespace ttql
