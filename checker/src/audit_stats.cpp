#include "audit_stats.hpp"

#include <mpfr.h>

#include <algorithm>

#include "checker.hpp"

namespace chk {
namespace {

// t_k = C(m,k) p^k q^(m-k), t_{j+1} = t_j (m-j) p / ((j+1) q), all positive, lower ends rounded down.
Tail enclose(std::uint64_t m, std::uint64_t k, const mpq_class& p, mpfr_prec_t bits) {
  if (k == 0) return Tail{1, 1};
  const mpfr_rnd_t dir[2] = {MPFR_RNDD, MPFR_RNDU};
  const mpq_class q = 1 - p;
  mpz_class binomial;
  mpz_bin_uiui(binomial.get_mpz_t(), m, k);
  mpfr_t t[2], s[2], pe[2], qe[2], x;
  mpfr_init2(x, bits);
  for (int e = 0; e < 2; ++e)
    mpfr_inits2(bits, t[e], s[e], pe[e], qe[e], nullptr), mpfr_set_q(pe[e], p.get_mpq_t(), dir[e]),
        mpfr_set_q(qe[e], q.get_mpq_t(), dir[e]);
  for (int e = 0; e < 2; ++e) {
    mpfr_set_z(t[e], binomial.get_mpz_t(), dir[e]);
    mpfr_pow_ui(x, pe[e], k, dir[e]), mpfr_mul(t[e], t[e], x, dir[e]);
    mpfr_pow_ui(x, qe[e], m - k, dir[e]), mpfr_mul(t[e], t[e], x, dir[e]);
    mpfr_set(s[e], t[e], dir[e]);
    for (std::uint64_t j = k; j < m; ++j) {
      mpfr_mul_ui(t[e], t[e], m - j, dir[e]), mpfr_div_ui(t[e], t[e], j + 1, dir[e]);
      mpfr_mul(t[e], t[e], pe[e], dir[e]), mpfr_div(t[e], t[e], qe[1 - e], dir[e]);  // the lower end divides by q's upper
      mpfr_add(s[e], s[e], t[e], dir[e]);
    }
  }
  Tail out;
  mpfr_get_q(out.lo.get_mpq_t(), s[0]);
  mpfr_get_q(out.hi.get_mpq_t(), s[1]);
  for (int e = 0; e < 2; ++e) mpfr_clears(t[e], s[e], pe[e], qe[e], nullptr);
  mpfr_clear(x);
  return out;
}

int compare(const Tail& t, const mpq_class& bound) { return t.hi < bound ? -1 : t.lo > bound ? 1 : 0; }

}  // namespace

Tail TailOracle::tail(std::uint64_t m, std::uint64_t k, const mpq_class& p, const std::string& ptr) {
  if (k > 0 && 256 * m > (std::uint64_t{1} << 26)) beyond_limit(ptr, "a binomial tail of more than 2^18 runs");
  return enclose(m, k, p, 256);
}

int TailOracle::sign(const Tail& t, std::uint64_t m, std::uint64_t k, const mpq_class& p, const mpq_class& bound,
                     const std::string& ptr) {
  if (const int s = compare(t, bound)) return s;
  if (k == 0) return 0;  // the tail is exactly 1, the bound
  for (mpfr_prec_t bits = 2048; bits <= 16384 && bits * m <= (std::uint64_t{1} << 26) && retries_-- > 0; bits *= 8)
    if (const int s = compare(enclose(m, k, p, bits), bound)) return s;
  beyond_limit(ptr, "a binomial tail too close to its bound to decide (docs/certificate-spec.md, Limits)");
}

int TailOracle::sign(std::uint64_t m, std::uint64_t k, const mpq_class& p, const mpq_class& bound,
                     const std::string& ptr) {
  return sign(tail(m, k, p, ptr), m, k, p, bound, ptr);
}

std::vector<bool> holm(const std::vector<HolmTest>& tests, const mpq_class& p, const mpq_class& alpha,
                       TailOracle& oracle) {
  const std::size_t n = tests.size();
  std::vector<mpq_class> lower, upper;
  for (const auto& t : tests) lower.push_back(t.tail.lo), upper.push_back(t.tail.hi);
  std::sort(lower.begin(), lower.end()), std::sort(upper.begin(), upper.end());
  // j from 1; an mpq_class, not a gmpxx expression that would outlive its temporary
  auto threshold = [&](std::size_t j) -> mpq_class { return alpha / mpq_class(static_cast<unsigned long>(n - j + 1)); };
  auto at_most = [&](const HolmTest& t, const mpq_class& bound) { return oracle.sign(t.tail, t.m, t.k, p, bound, t.ptr) <= 0; };
  std::size_t r = 0;
  for (std::size_t j = 1; j <= n; ++j) {
    const mpq_class tau = threshold(j);
    bool jth_at_most;  // the j-th smallest p-value <= tau
    if (upper[j - 1] <= tau) jth_at_most = true;
    else if (lower[j - 1] > tau) jth_at_most = false;
    else jth_at_most = std::count_if(tests.begin(), tests.end(), [&](const HolmTest& t) { return at_most(t, tau); }) >=
                       static_cast<std::ptrdiff_t>(j);
    if (!jth_at_most) break;
    r = j;
  }
  std::vector<bool> rejected(n, false);
  for (std::size_t i = 0; r > 0 && i < n; ++i) rejected[i] = at_most(tests[i], threshold(r));
  return rejected;
}

}  // namespace chk
