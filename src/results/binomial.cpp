#include "ttql/results/binomial.hpp"
#include "ttql/core/errors.hpp"

#include <stdexcept>
#include <vector>

namespace ttql {

mpq_class binomial_tail_at_least(std::uint64_t trials, std::uint64_t k, const mpq_class& p) {
  TTQL_EXPECT(p >= 0 && p <= 1 && k <= trials, "needs 0 <= p <= 1 and k <= trials");
  if (k == 0) return 1;
  // p = a/b: P(X >= k) = sum_{j >= k} C(n, j) a^j (b - a)^(n - j) / b^n, in integers.
  const mpz_class a = p.get_num(), b = p.get_den(), c = b - a;
  std::vector<mpz_class> c_pow(trials - k + 1);  // c^(n-j) for j = k..n, built from j = n down
  c_pow[trials - k] = 1;
  for (std::uint64_t j = trials; j > k; --j) c_pow[j - 1 - k] = c_pow[j - k] * c;
  mpz_class binom = 1, a_pow = 1, sum = 0;
  for (std::uint64_t j = 1; j <= k; ++j) {
    binom = binom * (trials - j + 1) / j;  // C(n, j), exact at every step
    a_pow *= a;
  }
  for (std::uint64_t j = k;; ++j) {
    sum += binom * a_pow * c_pow[j - k];
    if (j == trials) break;
    binom = binom * (trials - j) / (j + 1);
    a_pow *= a;
  }
  mpz_class den;
  mpz_pow_ui(den.get_mpz_t(), b.get_mpz_t(), trials);
  mpq_class r(sum, den);
  r.canonicalize();
  return r;
}

RatInterval clopper_pearson(std::uint64_t k, std::uint64_t trials, const mpq_class& alpha, int bits) {
  const mpq_class half = alpha / 2, scale = mpq_class(mpz_class(1) << bits);
  // Smallest multiple m / 2^bits with tail(m) >= target, for a tail increasing in p.
  auto search = [&](auto tail_increasing_in_p) {
    mpz_class lo = 0, hi = mpz_class(1) << bits;  // tail(lo) < half is not assumed: bisect on the predicate
    while (hi - lo > 1) {
      const mpz_class mid = (lo + hi) / 2;
      if (tail_increasing_in_p(mpq_class(mid) / scale)) hi = mid;
      else lo = mid;
    }
    return std::pair<mpz_class, mpz_class>{lo, hi};
  };
  RatInterval r{0, 1};
  if (k > 0) {
    // L solves P(X >= k | L) = alpha/2; the predicate "P(X >= k | p) >= alpha/2" is monotone.
    auto [lo, hi] = search([&](const mpq_class& p) { return binomial_tail_at_least(trials, k, p) >= half; });
    r.lo = mpq_class(lo) / scale;  // P(X >= k | lo) < alpha/2 or lo = 0: L >= lo
  }
  if (k < trials) {
    // U solves P(X <= k | U) = alpha/2, i.e. P(X >= k+1 | U) = 1 - alpha/2.
    auto [lo, hi] = search([&](const mpq_class& p) { return binomial_tail_at_least(trials, k + 1, p) > 1 - half; });
    r.hi = mpq_class(hi) / scale;  // P(X >= k+1 | hi) > 1 - alpha/2: U <= hi
  }
  r.lo.canonicalize();
  r.hi.canonicalize();
  return r;
}

}  // namespace ttql
