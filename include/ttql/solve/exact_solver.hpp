// Exact rational policy evaluation, improvement and Bellman-optimality verification.
#pragma once
#include "ttql/core/rational.hpp"

#include <cstddef>
#include <vector>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

// Each transition row as integers over one common denominator: P(s,a,s') = num / den.
struct ScaledRow {
  Integer den;
  std::vector<std::pair<std::size_t, Integer>> num;
};
std::vector<ScaledRow> scale_rows(const Mdp& m);

// The exact Bellman optimality backup (T q)(s,a) = r(s,a) + gamma * sum_s' P max_a' q(s',a').
// Precondition: q.size() == m.pairs(), rows == scale_rows(m).
std::vector<Rational> bellman_backup_exact(const Mdp& m, const std::vector<ScaledRow>& rows,
                                            const std::vector<Rational>& q);

// ||T q - q||_inf, exactly.
Rational bellman_residual_exact(const Mdp& m, const std::vector<ScaledRow>& rows, const std::vector<Rational>& q);

struct ExactSolution {
  std::vector<std::size_t> policy;  // for each s, the smallest optimal action
  std::vector<Rational> q;         // Q* exactly
  int evaluations = 0;              // exact policy evaluations performed
};

// Largest state count for which exact mode is attempted (a dense exact solve per policy).
inline constexpr std::size_t kExactMaxStates = 1000;  // 10 s per dense Q* there

// Exact policy iteration started at `initial_policy` (typically from the double solver):
// evaluates the policy exactly with FLINT's p-adic (Dixon) solver on the integer system,
// improves while some action is strictly better, and returns once
//   q(s,a) = r(s,a) + gamma * sum_s' P(s,a,s') v(s')  and  v(s) = max_a q(s,a)
// hold exactly for every s and a, i.e. q = T q. The fixed point of the contraction T is
// unique, so q is Q*. Precondition: m.states <= kExactMaxStates; throws std::logic_error
// if an internal invariant fails (a bug, never a verdict).
ExactSolution solve_exact(const Mdp& m, std::vector<std::size_t> initial_policy);

}  // namespace ttql
