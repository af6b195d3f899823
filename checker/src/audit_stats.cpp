#include "audit_stats.hpp"

#include <algorithm>

#include "checker.hpp"
#include "rates_interval.hpp"

namespace chk {
namespace {

// x^e for a rational x > 0: increasing in x, so from its ends rounded down and up.
Iv power(const mpq_class& x, std::uint64_t e, mpfr_prec_t bits) {
  Iv r(x, bits);
  return mpfr_pow_ui(r.lo, r.lo, e, MPFR_RNDD), mpfr_pow_ui(r.hi, r.hi, e, MPFR_RNDU), r;
}

// The sum of t_j = C(m,j) p^j q^(m-j) over j = from, from + step, ... up to `last` (step +1 or
// -1), enclosed in the MPFI interval s (outward rounding). Along the walk
// the ratio rho_j of consecutive terms decreases (upwards (m-j) p / ((j+1) q), downwards
// j q / ((m-j+1) p)) and rho_from < 1 (the caller checks), so the terms after t_J sum to at most
// t_J rho_J / (1 - rho_J): the walk stops once that is below 2^-bits of the sum, and it is
// added to the upper end. Terms about sqrt(m bits) around the mode, not m.
void walk(std::uint64_t m, std::uint64_t from, std::uint64_t last, int step, const mpq_class& p, mpfr_prec_t bits,
          Iv& s) {
  const mpq_class q = 1 - p;
  const Iv ratio(step > 0 ? mpq_class(p / q) : mpq_class(q / p), bits);  // the ratio's last factor
  mpz_class binomial;
  mpz_bin_uiui(binomial.get_mpz_t(), m, from);
  Iv t(bits), x = power(p, from, bits);
  mpfi_set_z(t.v, binomial.get_mpz_t()), mpfi_mul(t.v, t.v, x.v);
  x = power(q, m - from, bits), mpfi_mul(t.v, t.v, x.v), s = t;
  for (std::uint64_t j = from, count = 0; j != last; j += step, ++count) {
    if (count % 16 == 15) {
      auto z = [](std::uint64_t v) { return mpz_class(static_cast<unsigned long>(v)); };
      const mpq_class rho = step > 0 ? mpq_class(z(m - j) * p / (z(j + 1) * q)) : mpq_class(z(j) * q / (z(m - j + 1) * p));
      const mpq_class factor = rho / (1 - rho);
      mpfr_mul_q(x.hi, t.hi, factor.get_mpq_t(), MPFR_RNDU);  // bounds the terms after t_j
      if (mpfr_zero_p(x.hi) || (mpfr_regular_p(s.lo) && mpfr_get_exp(x.hi) < mpfr_get_exp(s.lo) - bits - 2)) {
        mpfr_add(s.hi, s.hi, x.hi, MPFR_RNDU);
        break;
      }
    }
    mpfi_mul_ui(t.v, t.v, step > 0 ? m - j : j), mpfi_div_ui(t.v, t.v, step > 0 ? j + 1 : m - j + 1);
    mpfi_mul(t.v, t.v, ratio.v), mpfi_add(s.v, s.v, t.v);
  }
}

// P(X >= k): from t_k upwards where the terms decrease from there ((m-k) p < (k+1) q), else
// 1 - P(X <= k-1) from t_{k-1} downwards.
Tail enclose(std::uint64_t m, std::uint64_t k, const mpq_class& p, mpfr_prec_t bits) {
  if (k == 0) return Tail{1, 1};
  const mpq_class q = 1 - p;
  Iv s(bits);
  if (mpz_class(static_cast<unsigned long>(m - k)) * p < mpz_class(static_cast<unsigned long>(k + 1)) * q) {
    walk(m, k, m, +1, p, bits, s);
  } else {
    walk(m, k - 1, 0, -1, p, bits, s), mpfi_ui_sub(s.v, 1, s.v);
    if (mpfr_sgn(s.lo) < 0) mpfr_set_ui(s.lo, 0, MPFR_RNDN);
  }
  Tail out;
  mpfr_get_q(out.lo.get_mpq_t(), s.lo), mpfr_get_q(out.hi.get_mpq_t(), s.hi);
  if (out.hi > 1) out.hi = 1;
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
