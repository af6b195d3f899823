// The checker's own reading of a ttql-mdp-pair/1 file (docs/input-format.md): exact numbers
// (decimals and fractions), the MDPs held compactly, and exact Bellman arithmetic on them.
#pragma once
#include <gmpxx.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rationals.hpp"

namespace chk {

// An input number's text ("0.1", "-2.5e-3", "1/3") as an exact rational; nullopt if it is
// not one (NaN, Inf, 1/0, exponent beyond +-10000, anything else).
std::optional<mpq_class> parse_number(const std::string& text);
mpq_class abs_of(const mpq_class& x);

struct Mdp {
  std::size_t S = 0, A = 0;
  mpq_class gamma;
  Rationals r;  // S*A
  mpq_class r_norm;  // ||r||inf, computed once at load (every bound and the Q* contract use it)
  // P in compressed rows: row i (= s*A + a) is entries row_start[i] .. row_start[i+1] - 1,
  // columns ascending, no zero probability.
  std::vector<std::uint64_t> row_start{0};
  std::vector<std::uint32_t> col;
  Rationals p;
  // Per-state choice sets: state s lists k[s] choices (1 <= k[s] <= A, A the most of any
  // state); k is empty when every state lists A. The MDP is held padded to A choices per
  // state, choice a >= k[s] an exact copy (row and reward) of choice k[s] - 1
  // (docs/certificate-spec.md, "Ragged pairs"): no certified quantity changes, and the certificates' grids stay S x A.
  std::vector<std::uint32_t> k;
  std::size_t choices(std::size_t s) const { return k.empty() ? A : k[s]; }
  // The real (s, a) pairs, sum of k[s]: the corrected Theorem 1's |S||A| (aliases are copies,
  // not further random entries of the union bound).
  std::uint64_t real_pairs() const {
    std::uint64_t n = 0;
    for (std::size_t s = 0; s < S; ++s) n += choices(s);
    return n;
  }
  // Read with normalize: the rows whose sum was not 1, and the largest |sum - 1| (rule 12).
  std::uint64_t rescaled_rows = 0;
  mpq_class largest_deviation;
  // A copy of row i (defined in rerun_audit.cpp: only the re-simulation needs it).
  std::vector<std::pair<std::size_t, mpq_class>> row(std::size_t i) const;
  bool same_transitions(const Mdp& o) const { return row_start == o.row_start && col == o.col && p == o.p; }
};

// An MDP of the auxiliary cube: the transitions, rewards and gamma of possibly different MDPs.
struct MdpRef {
  const Mdp& transitions;
  const Rationals& r;
  const mpq_class& gamma;
  const mpq_class& r_norm;  // ||r||inf
};

struct PairFile {
  std::string sha256, name;  // name: the document's "name" or the file's stem
  Mdp source, target;
  // Computed once at load: which components the two MDPs share, and their distances.
  bool same_P = false, same_r = false, same_gamma = false;
  mpq_class reward_distance, induced_distance, entrywise_distance;
};

// Validates the pair file's bytes; rows are divided by their sums iff `normalize`, otherwise
// each must sum to exactly 1. malformed() on any violation of the input rules.
PairFile load_pair(const std::string& bytes, const std::string& path, bool normalize);

// With (T q)(s,a) = r(s,a) + gamma sum_s' P(s,a,s') max_a' q(s',a'), visits (T q - q)(i) =
// num / den (den > 0, not reduced) for i = 0 .. S*A-1. Sums are taken over the common
// denominator D of q: the cost is linear in the size of D, not quadratic as a sum of reduced
// fractions. beyond_limit(ptr) if D has more than kMaxCommonDenominatorBits bits or
// bits(D) * S * A exceeds 2^30.
void bellman_residuals(MdpRef m, const std::vector<mpq_class>& q, const std::string& ptr,
                       const std::function<void(std::size_t, const mpz_class& num, const mpz_class& den)>& visit);

// Q* of m exactly, by policy iteration from `policy` in exact rationals (the checker's own
// solve, rule 8c), or nullopt beyond rule 8c's reach: more than kMaxRedecideStates states, or
// rows whose sizes (digits of the common denominator of a row's P, r and gamma, plus those of
// its largest numerator; the largest over a state's actions) sum beyond kMaxRedecideDigits.
std::optional<std::vector<mpq_class>> exact_qstar(MdpRef m, std::vector<std::size_t> policy);

}  // namespace chk
