// The safe conditions of the runs (include/ttql/sim/run.hpp), decided exactly in rationals,
// so that tests can check the runs' double-precision decisions against them:
//   Algorithm 2 (mnbe-safe):  transfer iff MNBE(Q_source) <= MNBE(Q_n) on the target's model;
//   Theorem 4 (oracle-safe):  transfer iff beta_hat_n = Delta / E_n <= 1, i.e.
//                             MNE(Q_source) <= MNE(Q_n), both against the target's exact Q*;
//   sampled (sampled-mnbe-safe): Algorithm 2 with each Bellman error estimated from one draw
//                             s'_sa per (s,a): max |Q(s,a) - r(s,a) - gamma max_a' Q(s'_sa, a')|.
#pragma once
#include "ttql/core/rational.hpp"

#include <cstdint>
#include <vector>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

struct SafeConditionResult {
  Rational mnbe_source, mnbe_current;  // the two quantities compared (errors for the oracle)
  bool transfer = false;
};

// Algorithm 2. Preconditions: both vectors have target.pairs() entries (index s*A + a).
SafeConditionResult safe_condition_exact(const Mdp& target, const std::vector<Rational>& q_source,
                                         const std::vector<Rational>& q_current);

// Theorem 4's condition: compares MNE(q_source) and MNE(q_current) against q_star.
// Throws std::invalid_argument if the sizes differ.
SafeConditionResult oracle_safe_condition_exact(const std::vector<Rational>& q_star, const std::vector<Rational>& q_source,
                                                const std::vector<Rational>& q_current);

// The sampled condition with draws[sa] = s'_sa. Throws std::invalid_argument on a size mismatch
// or a draw outside the states.
SafeConditionResult sampled_safe_condition_exact(const Mdp& target, const std::vector<std::uint32_t>& draws,
                                                 const std::vector<Rational>& q_source,
                                                 const std::vector<Rational>& q_current);

}  // namespace ttql
