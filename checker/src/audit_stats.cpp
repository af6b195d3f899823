#include "audit_stats.hpp"

#include <mpfr.h>

#include <algorithm>

#include "checker.hpp"

namespace chk {
namespace {

// The sum of t_j = C(m,j) p^j q^(m-j) over j = from, from + step, ... up to `last` (step +1 or
// -1), enclosed in [s[0], s[1]]: the lower ends rounded down, the upper ends up. Along the walk
// the ratio rho_j of consecutive terms decreases (upwards (m-j) p / ((j+1) q), downwards
// j q / ((m-j+1) p)) and rho_from < 1 (the caller checks), so the terms after t_J sum to at most
// t_J rho_J / (1 - rho_J): the walk stops once that is below 2^-bits of the sum, and it is
// added to the upper end. Terms about sqrt(m bits) around the mode, not m.
void walk(std::uint64_t m, std::uint64_t from, std::uint64_t last, int step, const mpq_class& p, mpfr_prec_t bits,
          mpfr_t s[2]) {
  const mpfr_rnd_t dir[2] = {MPFR_RNDD, MPFR_RNDU};
  const mpq_class q = 1 - p;
  // the ratio's last factor: p/q upwards, q/p downwards, its ends rounded down and up
  const mpq_class& num = step > 0 ? p : q;
  const mpq_class& den = step > 0 ? q : p;
  mpz_class binomial;
  mpz_bin_uiui(binomial.get_mpz_t(), m, from);
  mpfr_t t[2], ne[2], de[2], x;
  mpfr_init2(x, bits);
  for (int e = 0; e < 2; ++e) {
    mpfr_inits2(bits, t[e], ne[e], de[e], nullptr);
    mpfr_set_q(ne[e], num.get_mpq_t(), dir[e]), mpfr_set_q(de[e], den.get_mpq_t(), dir[e]);
    mpfr_set_q(x, p.get_mpq_t(), dir[e]);
    mpfr_set_z(t[e], binomial.get_mpz_t(), dir[e]);
    mpfr_pow_ui(x, x, from, dir[e]), mpfr_mul(t[e], t[e], x, dir[e]);
    mpfr_set_q(x, q.get_mpq_t(), dir[e]);
    mpfr_pow_ui(x, x, m - from, dir[e]), mpfr_mul(t[e], t[e], x, dir[e]);
    mpfr_set(s[e], t[e], dir[e]);
  }
  for (std::uint64_t j = from, count = 0; j != last; j += step, ++count) {
    if (count % 16 == 15) {
      auto z = [](std::uint64_t v) { return mpz_class(static_cast<unsigned long>(v)); };
      const mpq_class rho = step > 0 ? mpq_class(z(m - j) * p / (z(j + 1) * q)) : mpq_class(z(j) * q / (z(m - j + 1) * p));
      const mpq_class factor = rho / (1 - rho);
      mpfr_mul_q(x, t[1], factor.get_mpq_t(), MPFR_RNDU);  // bounds the terms after t_j
      if (mpfr_zero_p(x) || (mpfr_regular_p(s[0]) && mpfr_get_exp(x) < mpfr_get_exp(s[0]) - bits - 2)) {
        mpfr_add(s[1], s[1], x, MPFR_RNDU);
        break;
      }
    }
    const unsigned long up = step > 0 ? m - j : j, down = step > 0 ? j + 1 : m - j + 1;
    for (int e = 0; e < 2; ++e) {
      mpfr_mul_ui(t[e], t[e], up, dir[e]), mpfr_div_ui(t[e], t[e], down, dir[e]);
      mpfr_mul(t[e], t[e], ne[e], dir[e]), mpfr_div(t[e], t[e], de[1 - e], dir[e]);  // the lower end divides by the upper
      mpfr_add(s[e], s[e], t[e], dir[e]);
    }
  }
  for (int e = 0; e < 2; ++e) mpfr_clears(t[e], ne[e], de[e], nullptr);
  mpfr_clear(x);
}

// P(X >= k): from t_k upwards where the terms decrease from there ((m-k) p < (k+1) q), else
// 1 - P(X <= k-1) from t_{k-1} downwards.
Tail enclose(std::uint64_t m, std::uint64_t k, const mpq_class& p, mpfr_prec_t bits) {
  if (k == 0) return Tail{1, 1};
  const mpq_class q = 1 - p;
  mpfr_t s[2];
  mpfr_inits2(bits, s[0], s[1], nullptr);
  const bool above = mpz_class(static_cast<unsigned long>(m - k)) * p < mpz_class(static_cast<unsigned long>(k + 1)) * q;
  if (above) {
    walk(m, k, m, +1, p, bits, s);
  } else {
    walk(m, k - 1, 0, -1, p, bits, s);
    mpfr_ui_sub(s[1], 1, s[1], MPFR_RNDD), mpfr_ui_sub(s[0], 1, s[0], MPFR_RNDU);
    mpfr_swap(s[0], s[1]);
    if (mpfr_sgn(s[0]) < 0) mpfr_set_ui(s[0], 0, MPFR_RNDN);
  }
  Tail out;
  mpfr_get_q(out.lo.get_mpq_t(), s[0]);
  mpfr_get_q(out.hi.get_mpq_t(), s[1]);
  if (out.hi > 1) out.hi = 1;
  mpfr_clears(s[0], s[1], nullptr);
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
  // 0 < p < 1 and 1 <= k <= m: p^m <= P(X >= k) <= 1 - q^m, strictly inside (0, 1). A tail
  // within 10^-16 of 1 has the p-value bracket's upper end 1, which no precision could separate.
  if (bound >= 1) return -1;
  if (bound <= 0) return 1;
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
