// The statistics of rule 14 (Theorem 1 audits), in this checker's own MPFR/GMP code:
// binomial tails, their comparisons with rational bounds, and Holm's step-down procedure.
#pragma once
#include <gmpxx.h>

#include <cstdint>
#include <string>
#include <vector>

namespace chk {

// An enclosure lo <= P(X >= k) <= hi, X ~ Binomial(m, p), 0 < p < 1, k <= m (k = 0: [1, 1]).
struct Tail {
  mpq_class lo, hi;
};

// Computes tails at 256 bits and decides comparisons, retrying a near tie at 2048 and 16384
// bits (at most `retries` times per certificate: near ties are made on purpose); a tie
// beyond that is beyond the limit (reported at `ptr`).
class TailOracle {
 public:
  explicit TailOracle(int retries) : retries_(retries) {}
  Tail tail(std::uint64_t m, std::uint64_t k, const mpq_class& p, const std::string& ptr);
  // The sign of P(X >= k) - bound.
  int sign(std::uint64_t m, std::uint64_t k, const mpq_class& p, const mpq_class& bound, const std::string& ptr);
  // The same, from t = tail(m, k, p, ...) first.
  int sign(const Tail& t, std::uint64_t m, std::uint64_t k, const mpq_class& p, const mpq_class& bound,
           const std::string& ptr);

 private:
  int retries_;
};

// One hypothesis of a Holm family: its p-value P(X >= k), X ~ Binomial(m, p), and an enclosure.
struct HolmTest {
  std::uint64_t m, k;
  Tail tail;
  std::string ptr;
};

// Holm's step-down at level alpha: result[i] iff H_i is rejected. Sort-free: r = the first j
// with p_(j) > alpha / (n - j + 1), minus 1, where p_(j) (the j-th smallest value) lies between the
// j-th smallest lower and upper ends of the enclosures; then H_i is rejected iff
// p_i <= alpha / (n - r + 1) (every p-value outside the first r exceeds it).
std::vector<bool> holm(const std::vector<HolmTest>& tests, const mpq_class& p, const mpq_class& alpha,
                       TailOracle& oracle);

}  // namespace chk
