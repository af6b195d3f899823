#include "ttql/results/rates.hpp"

#include <algorithm>
#include <stdexcept>

namespace ttql {
namespace {

Real integer(std::uint64_t n, unsigned precision) { return Real(mpq_class(mpz_class(std::to_string(n), 10)), precision); }
Real rational(const mpq_class& q, unsigned precision) { return Real(q, precision); }

// t^(-s) for integer t >= 1 and rational s >= 0.
Real inverse_power(std::uint64_t t, const mpq_class& s, unsigned precision) {
  if (t == 1 || s == 0) return rational(1, precision);
  return exp(rational(-s, precision) * log(integer(t, precision)));
}

// integral_a^b x^(-s) dx for 1 <= a <= b, s >= 0 rational, as an enclosure.
Real integral_of_power(const Real& a, const Real& b, const mpq_class& s, unsigned precision) {
  const mpq_class t = 1 - s;  // integral = a^t ((b/a)^t - 1) / t, = ln(b/a) when t = 0
  const Real L = log(b / a);
  if (t == 0) return L;
  const Real tr = rational(t, precision);
  return exp(tr * log(a)) * expm1(tr * L) / tr;
}

}  // namespace

void sweep_rates(const DiscountedRatios& ratios, const std::vector<std::uint64_t>& ns, unsigned precision,
                 bool with_power_sum, const std::function<void(std::uint64_t, const RateValues&)>& visit) {
  if (!std::is_sorted(ns.begin(), ns.end()) || (!ns.empty() && (ns.front() < 1 || ns.back() > ratios.max_n())))
    throw std::invalid_argument("sweep_rates: n values must be ascending, >= 1 and <= max_n");
  if (with_power_sum && !ratios.is_constant()) throw std::invalid_argument("sweep_rates: power sum needs constant c");
  // Every quantity is positive (c_n >= 0), so lower ends round down and upper ends up. Each
  // step works from outward roundings [c_lo, c_hi] of c_n: no rational arithmetic per step.
  mpfr_t a_lo, a_hi, u_lo, u_hi, s_lo, s_hi, f_lo, f_hi, t, c_lo, c_hi, nf;
  mpfr_ptr all[] = {a_lo, a_hi, u_lo, u_hi, s_lo, s_hi, f_lo, f_hi, t, c_lo, c_hi, nf};
  for (mpfr_ptr x : all) {
    mpfr_init2(x, precision);
    mpfr_set_ui(x, 1, MPFR_RNDN);  // alpha_1 = u_1 = (power sum)_1 = 1
  }
  auto load_c = [&](const mpq_class& c) {
    mpfr_set_q(c_lo, c.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(c_hi, c.get_mpq_t(), MPFR_RNDU);
  };
  if (ratios.is_constant()) load_c(ratios.constant);
  const Real minus_two_c = Real(mpq_class(-2 * ratios.constant), precision);
  std::size_t next = 0;
  for (std::uint64_t n = 1; next < ns.size(); ++n) {
    mpfr_set_ui(nf, n, MPFR_RNDN);  // exact: n < 2^53 <= 2^precision
    if (ns[next] == n) {
      mpfr_sqr(f_lo, nf, MPFR_RNDU);  // n^2 rounded up, for the lower end of u / n^2
      mpfr_sqr(f_hi, nf, MPFR_RNDD);
      mpfr_div(f_lo, u_lo, f_lo, MPFR_RNDD);
      mpfr_div(f_hi, u_hi, f_hi, MPFR_RNDU);
      RateValues v{Real::from_endpoints(a_lo, a_hi, precision), Real::from_endpoints(f_lo, f_hi, precision),
                   Real::from_endpoints(s_lo, s_hi, precision)};
      while (next < ns.size() && ns[next] == n) ++next;
      visit(n, v);
      if (next == ns.size()) break;
    }
    // alpha_{n+1} = alpha_n (n + c_n)/(n + 1);  u_{n+1} = 1 + ((n + c_n)/n)^2 u_n
    if (!ratios.is_constant()) load_c(ratios.at(n));
    mpfr_add(t, nf, c_lo, MPFR_RNDD);  // n + c_n, lower
    mpfr_div_ui(f_lo, t, n + 1, MPFR_RNDD);
    mpfr_mul(a_lo, a_lo, f_lo, MPFR_RNDD);
    mpfr_div_ui(f_lo, t, n, MPFR_RNDD);
    mpfr_sqr(f_lo, f_lo, MPFR_RNDD);
    mpfr_mul(u_lo, u_lo, f_lo, MPFR_RNDD);
    mpfr_add_ui(u_lo, u_lo, 1, MPFR_RNDD);
    mpfr_add(t, nf, c_hi, MPFR_RNDU);  // n + c_n, upper
    mpfr_div_ui(f_hi, t, n + 1, MPFR_RNDU);
    mpfr_mul(a_hi, a_hi, f_hi, MPFR_RNDU);
    mpfr_div_ui(f_hi, t, n, MPFR_RNDU);
    mpfr_sqr(f_hi, f_hi, MPFR_RNDU);
    mpfr_mul(u_hi, u_hi, f_hi, MPFR_RNDU);
    mpfr_add_ui(u_hi, u_hi, 1, MPFR_RNDU);
    if (with_power_sum && ratios.constant != 0) {  // += (n+1)^(-2c)
      const Real term = exp(minus_two_c * log(Real(mpq_class(static_cast<unsigned long>(n + 1)), precision)));
      mpfr_add(s_lo, s_lo, term.lo(), MPFR_RNDD);
      mpfr_add(s_hi, s_hi, term.hi(), MPFR_RNDU);
    } else if (with_power_sum) {
      mpfr_add_ui(s_lo, s_lo, 1, MPFR_RNDD);
      mpfr_add_ui(s_hi, s_hi, 1, MPFR_RNDU);
    }
  }
  for (mpfr_ptr x : all) mpfr_clear(x);
}

Real alpha_closed_form(std::uint64_t n, const mpq_class& c, unsigned precision) {
  if (c < 0) throw std::invalid_argument("alpha_closed_form: c < 0");
  const Real nn = integer(n, precision), cc = rational(c, precision), one = rational(1, precision);
  return exp(lngamma(nn + cc) - lngamma(one + cc) - lngamma(nn + one));
}

Real power_sum(std::uint64_t n, const mpq_class& s, unsigned precision, std::uint64_t head) {
  Real sum = rational(0, precision);
  const std::uint64_t direct = std::min(n, head);
  for (std::uint64_t t = 1; t <= direct; ++t) sum = sum + inverse_power(t, s, precision);
  return n <= head ? sum : sum + power_sum_tail(head, n, s, precision);
}

Real power_sum_tail(std::uint64_t head, std::uint64_t n, const mpq_class& s, unsigned precision) {
  if (n <= head) throw std::invalid_argument("power_sum_tail: needs n > head");
  // x^-s is non-increasing: int_{head+1}^{n+1} <= sum_{t=head+1}^{n} <= int_{head}^{n}.
  const Real lower = integral_of_power(integer(head + 1, precision), integer(n + 1, precision), s, precision);
  const Real upper = integral_of_power(integer(head, precision), integer(n, precision), s, precision);
  return Real::from_endpoints(lower.lo(), upper.hi(), precision);
}

Real s_with_tail_bound(std::uint64_t n, const mpq_class& c, unsigned precision, std::uint64_t head) {
  if (c < 0 || c > 1) throw std::invalid_argument("s_with_tail_bound: needs 0 <= c <= 1");
  // sum_{m=1}^{min(n,head)} R(m)^-2 by the recurrence R(m+1) = R(m) (m + c)/m, R(1) = Gamma(1+c).
  const Real cc = rational(c, precision), one = rational(1, precision);
  const Real r1 = exp(lngamma(one + cc));
  Real r = r1, sum = one / (r1 * r1);
  const std::uint64_t direct = std::min(n, head);
  for (std::uint64_t m = 1; m < direct; ++m) {
    const mpq_class m_q(mpz_class(std::to_string(m), 10));
    r = r * rational((m_q + c) / m_q, precision);
    sum = sum + one / (r * r);
  }
  if (n > head) {
    const mpq_class two_c = 2 * c;
    const Real lower = integral_of_power(integer(head + 1, precision), integer(n + 1, precision), two_c, precision);
    const Real upper_plain = integral_of_power(integer(head, precision), integer(n, precision), two_c, precision);
    const mpq_class h1(mpz_class(std::to_string(head + 1), 10));
    const Real factor = exp(rational(2 - 2 * c, precision) * log(rational(1 + c / h1, precision)));
    const Real upper = upper_plain * factor;
    sum = sum + Real::from_endpoints(lower.lo(), upper.hi(), precision);
  }
  const Real nn = integer(n, precision);
  const Real rn2 = exp(rational(2, precision) * (lngamma(nn + cc) - lngamma(nn)));
  return rn2 * sum / (nn * nn);
}

Real harmonic_range(std::uint64_t a, std::uint64_t b, unsigned precision) {
  if (a < 1 || a > b) throw std::invalid_argument("harmonic_range: needs 1 <= a <= b");
  if (b - a < 100000) {
    Real sum = rational(0, precision);
    for (std::uint64_t i = a; i <= b; ++i) sum = sum + rational(mpq_class(1, mpz_class(std::to_string(i), 10)), precision);
    return sum;
  }
  // H_m enclosure from Euler-Maclaurin with its remainder in (0, 1/(120 m^4)).
  auto H = [&](std::uint64_t m) {
    if (m == 0) return rational(0, precision);
    const mpq_class mq(mpz_class(std::to_string(m), 10));
    const Real base = log(integer(m, precision)) + euler_gamma(precision) +
                      rational(1 / (2 * mq) - 1 / (12 * mq * mq), precision);
    const Real remainder = Real::from_endpoints(Real(mpq_class(0), precision).lo(),
                                                Real(1 / (120 * mq * mq * mq * mq), precision).hi(), precision);
    return base + remainder;
  };
  return H(b) - H(a - 1);
}

mpq_class alpha_exact(std::uint64_t n, const DiscountedRatios& ratios) {
  mpq_class alpha = 1;
  for (std::uint64_t i = 1; i < n; ++i) alpha *= (mpq_class(mpz_class(std::to_string(i), 10)) + ratios.at(i)) / (i + 1);
  return alpha;
}

mpq_class s_exact(std::uint64_t n, const DiscountedRatios& ratios) {
  // Direct from the definition: w_0 = 1/n, w_k = w_{k-1} (n - k + c_{n-k}) / (n - k).
  const mpq_class nq(mpz_class(std::to_string(n), 10));
  mpq_class w = 1 / nq, s = w * w;
  for (std::uint64_t k = 1; k < n; ++k) {
    const mpq_class i(mpz_class(std::to_string(n - k), 10));
    w *= (i + ratios.at(n - k)) / i;
    s += w * w;
  }
  return s;
}

}  // namespace ttql
