// Rigorous Bellman residuals of floating-point Q-functions, with outward rounding.
#pragma once
#include <cstddef>
#include <vector>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

// The MDP's data rounded outward to doubles: every exact value x has lo <= x <= hi, where
// the rewards are those of the MDP times 2^-reward_scale (an exact change of units: Q* and
// every Bellman residual scale by the same power of two).
struct OutwardModel {
  std::size_t states = 0, actions = 0;
  double gamma_lo = 0, gamma_hi = 0;
  std::vector<double> reward_lo, reward_hi;  // size S*A
  std::vector<std::size_t> row_start;        // size S*A + 1, into next / p_*
  std::vector<std::size_t> next;
  std::vector<double> p_lo, p_hi;
  long reward_scale = 0;
};
OutwardModel to_outward_model(const Mdp& m, long reward_scale = 0);

// An upper bound, rigorous for the exact MDP behind `model`, on
// ||T q - q||_inf = max_{s,a} |r(s,a) + gamma sum_s' P(s,a,s') max_a' q(s',a') - q(s,a)|,
// where q holds exact doubles. One pass over the nonzeros, under upward rounding.
// Precondition: q.size() == S*A. Throws std::domain_error if q has a non-finite entry.
double residual_upper_bound(const OutwardModel& model, const std::vector<double>& q);

}  // namespace ttql
