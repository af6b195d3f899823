// Certified optimal Q-functions: exact (rational) or as a residual enclosure.
#pragma once
#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

#include "ttql/interval.hpp"
#include "ttql/mdp.hpp"

namespace ttql {

enum class SolveMode { automatic, exact, enclose };

// Largest state count that `automatic` solves exactly; beyond it, enclosure mode.
inline constexpr std::size_t kAutoExactMaxStates = 100;
// An exact Q* is written as the witness only while its text stays below this many
// characters; otherwise the witness is a 20-digit decimal rounding with its residual.
inline constexpr std::size_t kExactWitnessMaxChars = 65536;

struct QStarCertificate {
  std::string method;                // "exact" or "enclose": how Q* was certified
  std::vector<std::size_t> policy;   // greedy for the witness (optimal in exact mode)
  std::vector<RatInterval> q;        // enclosure of Q*(s,a), index s*A+a
  // The witness: q_hat with residual_bound >= ||T q_hat - q_hat||_inf and
  // radius = residual_bound / (1 - gamma). An exact witness has residual_bound = 0
  // and q_hat = Q*.
  std::vector<mpq_class> q_hat;
  mpq_class residual_bound, radius;
  bool exact_witness() const { return residual_bound == 0; }
  std::optional<std::vector<mpq_class>> exact_q;  // Q* when solved exactly (not written)
  int double_iterations = 0, exact_evaluations = 0;
};

// Certifies Q* of m. Exact mode (automatic for m.states <= kAutoExactMaxStates):
// double policy iteration proposes a policy, solve_exact verifies optimality exactly.
// Enclosure mode: q_hat = the double solution, residual_bound from one outward-rounded
// backup. Postcondition: Q*(s,a) lies in q[s*A+a] for every (s,a).
// `exact_witness_max_chars` bounds the text of an exact witness (tests lower it).
QStarCertificate certify_qstar(const Mdp& m, SolveMode mode, std::size_t exact_witness_max_chars = kExactWitnessMaxChars);

}  // namespace ttql
