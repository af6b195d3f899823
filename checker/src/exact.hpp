// Exact numbers of the MDP input (decimals and fractions) and exact Bellman arithmetic.
#pragma once
#include <gmpxx.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace chk {

// An input number's text ("0.1", "-2.5e-3", "1/3") as an exact rational; nullopt if it is
// not one (NaN, Inf, 1/0, exponent beyond +-10000, anything else).
std::optional<mpq_class> parse_number(const std::string& text);

struct Mdp {
  std::size_t S = 0, A = 0;
  mpq_class gamma;
  std::vector<mpq_class> r;                                      // S*A
  std::vector<std::vector<std::pair<std::size_t, mpq_class>>> P;  // S*A rows, sorted, no zeros
  bool operator==(const Mdp&) const = default;
};

// With (T q)(s,a) = r(s,a) + gamma sum_s' P(s,a,s') max_a' q(s',a'), visits (T q - q)(i) = num / den (den > 0, not reduced) for i = 0 .. S*A-1. Every sum is
// taken over the common denominator D of q, so the cost is linear in the size of D, not
// quadratic as a sum of reduced fractions would be. beyond_limit(ptr) if D has more than
// kMaxCommonDenominatorBits bits or bits(D) * S * A exceeds 2^30.
void bellman_residuals(const Mdp& m, const std::vector<mpq_class>& q, const std::string& ptr,
                       const std::function<void(std::size_t, const mpz_class& num, const mpz_class& den)>& visit);

mpq_class abs_of(const mpq_class& x);

}  // namespace chk
