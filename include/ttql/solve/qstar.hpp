// Certified optimal Q-functions: exact (rational) or as a residual enclosure.
#pragma once
#include "ttql/core/rational.hpp"

#include <optional>
#include <string>
#include <vector>

#include "ttql/core/interval.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

enum class SolveMode { automatic, exact, enclose };

// Largest state count that `automatic` solves exactly; beyond it, or where exact mode's
// predicted cost is above kAutoExactMaxWork (exact_cost.hpp), enclosure mode. At 200
// states an exact Q* costs 0.15 s with FLINT (docs/benchmarks.md), what it cost at 100
// states with the elimination it replaced.
inline constexpr std::size_t kAutoExactMaxStates = 200;
// An exact Q* is written as the witness only while its text stays below this many
// characters; otherwise the witness is a 20-digit decimal rounding with its residual.
inline constexpr std::size_t kExactWitnessMaxChars = 65536;

// The precision contract of docs/certificate-spec.md (rule 8b): every Q* radius is at most
// min(2^-20 ||r|| / (1 - gamma), 2^-36 ||r|| / (1 - gamma)^2), so that no run can widen a Q*
// (truly) and turn a decided instance undecided. The double proposer's radius is about 1e-15
// (sparse rows) to 3e-14 (1000 dense states) of ||r|| / (1 - gamma)^2; beyond the contract a
// run falls back to exact mode.
inline constexpr unsigned kQStarContractBits = 20, kQStarContractSquaredBits = 36;
Rational qstar_radius_contract(const Mdp& m);
// Rule 8c's reach, mirrored: the checker solves Q* of m itself (so decides exactly what rests
// on it) when m has at most 50 states and its rows' sizes sum to at most 2000 digits (a row
// (s, a): the digits of the lcm of the denominators of its P, r and gamma plus those of its
// largest numerator; per state the largest over its actions).
bool checker_solves_exactly(const Mdp& m);

struct QStarCertificate {
  std::string method;                // "exact" or "enclose": how Q* was certified
  std::string method_reason;         // why `automatic` chose enclosure mode ("" otherwise)
  std::vector<std::size_t> policy;   // for each s the smallest a maximising q_hat(s, a)
  // The witness: q_hat with residual_bound >= ||T q_hat - q_hat||_inf and
  // radius = residual_bound / (1 - gamma). An exact witness has residual_bound = 0 and
  // q_hat = Q*. q_hat is held as rationals (exact mode) or as doubles times 2^q_hat_scale,
  // each exactly a dyadic rational (enclosure mode): exactly one of the two vectors is filled.
  std::vector<Rational> q_hat_rational;
  std::vector<double> q_hat_dyadic;
  long q_hat_scale = 0;
  Rational residual_bound, radius;
  std::optional<std::vector<Rational>> exact_q;  // Q* when solved exactly (not written)
  int double_iterations = 0, exact_evaluations = 0;

  bool exact_witness() const { return residual_bound == 0; }
  std::size_t size() const { return q_hat_rational.empty() ? q_hat_dyadic.size() : q_hat_rational.size(); }
  Rational q_hat(std::size_t i) const {
    Rational x;
    q_hat(i, x);
    return x;
  }
  // The same into `out`, reusing its storage (for loops over every entry).
  void q_hat(std::size_t i, Rational& out) const {
    if (!q_hat_rational.empty()) {
      out = q_hat_rational[i];
      return;
    }
    mpq_set_d(out.backend().data(), q_hat_dyadic[i]);  // exact: a double is a dyadic rational
    if (q_hat_scale > 0) mpq_mul_2exp(out.backend().data(), out.backend().data(), static_cast<mp_bitcnt_t>(q_hat_scale));
    if (q_hat_scale < 0) mpq_div_2exp(out.backend().data(), out.backend().data(), static_cast<mp_bitcnt_t>(-q_hat_scale));
  }
  // The certified enclosure [q_hat - radius, q_hat + radius] of Q*(s, a), i = s*A + a.
  RatInterval enclosure(std::size_t i) const {
    const Rational c = q_hat(i);
    return {c - radius, c + radius};
  }
};

// Certifies Q* of m. Exact mode (automatic for m.states <= kAutoExactMaxStates and a
// predicted cost within kAutoExactMaxWork; explicit exact mode refused by
// check_exact_feasible, std::invalid_argument):
// double policy iteration proposes a policy, solve_exact verifies optimality exactly.
// Enclosure mode: q_hat = the double solution, residual_bound from one outward-rounded
// backup. Rewards far outside double range are scaled by a power of two for both (exact),
// and a proposer that fails (a singular solve, an overflow) is replaced by the greedy policy
// of r (exact mode) or q_hat = 0 (enclosure mode): slower or wider, never wrong.
// Postcondition: Q*(s,a) lies in enclosure(s*A+a) for every (s,a).
// `exact_witness_max_chars` bounds the text of an exact witness (tests lower it).
QStarCertificate certify_qstar(const Mdp& m, SolveMode mode, std::size_t exact_witness_max_chars = kExactWitnessMaxChars);

}  // namespace ttql
