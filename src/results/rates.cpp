#include "ttql/results/rates.hpp"

#include "ttql/core/real_hull.hpp"

#include <algorithm>
#include <stdexcept>

#include "ttql/core/errors.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {
namespace {

Real integer(std::uint64_t n, unsigned precision) { return Real(rational_from_u64(n), precision); }
Real rational(const Rational& q, unsigned precision) { return Real(q, precision); }

// t^(-s) for integer t >= 1 and rational s >= 0.
Real inverse_power(std::uint64_t t, const Rational& s, unsigned precision) {
  if (t == 1 || s == 0) return rational(1, precision);
  return exp(rational(-s, precision) * log(integer(t, precision)));
}

// integral_a^b x^(-s) dx for 1 <= a <= b, s >= 0 rational, as an enclosure.
Real integral_of_power(const Real& a, const Real& b, const Rational& s, unsigned precision) {
  const Rational t = 1 - s;  // integral = a^t ((b/a)^t - 1) / t, = ln(b/a) when t = 0
  const Real L = log(b / a);
  if (t == 0) return L;
  const Real tr = rational(t, precision);
  return exp(tr * log(a)) * expm1(tr * L) / tr;
}

}  // namespace

void sweep_rates(const DiscountedRatios& ratios, const std::vector<std::uint64_t>& ns, unsigned precision,
                 bool with_power_sum, const std::function<void(std::uint64_t, const RateValues&)>& visit) {
  TTQL_EXPECT(std::is_sorted(ns.begin(), ns.end()) && (ns.empty() || (ns.front() >= 1 && ns.back() <= ratios.max_n())),
              "n values must be ascending, >= 1 and <= max_n");
  TTQL_EXPECT(!with_power_sum || ratios.is_constant(), "the power sum needs a constant c");
  // Every quantity is positive (c_n >= 0), so MPFI's operations round lower ends down and
  // upper ends up, in place. Each step works from the enclosure of c_n: no rational
  // arithmetic per step.
  Real alpha(Rational(1), precision), u(Rational(1), precision), psum(Rational(1), precision);  // n = 1: all 1
  Real c(precision), nf(precision), n_plus_c(precision), f(precision), n_squared(precision);
  Real power(Rational(1), precision);  // n^c
  const Real one(Rational(1), precision);
  if (ratios.is_constant()) c.assign(ratios.constant);
  std::size_t next = 0;
  for (std::uint64_t n = 1; next < ns.size(); ++n) {
    nf.assign_integer(n);  // exact: n < 2^53 <= 2^precision
    if (ns[next] == n) {
      n_squared = nf;
      n_squared.square();
      f = u;
      f /= n_squared;  // S_n = u_n / n^2
      const RateValues v{alpha, f, psum, power};
      while (next < ns.size() && ns[next] == n) ++next;
      visit(n, v);
      if (next == ns.size()) break;
    }
    // alpha_{n+1} = alpha_n (n + c_n)/(n + 1);  u_{n+1} = 1 + ((n + c_n)/n)^2 u_n
    if (!ratios.is_constant()) c.assign(ratios.at(n));
    n_plus_c = nf;
    n_plus_c += c;
    f = n_plus_c;
    alpha *= f.divide_by_integer(n + 1);
    f = n_plus_c;
    u *= f.divide_by_integer(n).square();
    u.add_integer(1);
    if (with_power_sum && ratios.constant != 0) {  // += (n+1)^(-2c) = 1 / ((n+1)^c)^2
      power = integer_power(n + 1, ratios.constant, precision);
      f = power;
      f.square();
      psum += one / f;
    } else if (with_power_sum) {
      psum.add_integer(1);
    }
  }
}

Real alpha_closed_form(std::uint64_t n, const Rational& c, unsigned precision) {
  TTQL_EXPECT(c >= 0, "c < 0");
  const Real nn = integer(n, precision), cc = rational(c, precision), one = rational(1, precision);
  return exp(lngamma(nn + cc) - lngamma(one + cc) - lngamma(nn + one));
}

Real power_sum(std::uint64_t n, const Rational& s, unsigned precision, std::uint64_t head) {
  Real sum = rational(0, precision);
  const std::uint64_t direct = std::min(n, head);
  for (std::uint64_t t = 1; t <= direct; ++t) sum = sum + inverse_power(t, s, precision);
  return n <= head ? sum : sum + power_sum_tail(head, n, s, precision);
}

Real power_sum_tail(std::uint64_t head, std::uint64_t n, const Rational& s, unsigned precision) {
  TTQL_EXPECT(n > head, "needs n > head");
  // x^-s is non-increasing: int_{head+1}^{n+1} <= sum_{t=head+1}^{n} <= int_{head}^{n}.
  const Real lower = integral_of_power(integer(head + 1, precision), integer(n + 1, precision), s, precision);
  const Real upper = integral_of_power(integer(head, precision), integer(n, precision), s, precision);
  return Real::from_endpoints(lower.lo(), upper.hi(), precision);
}

Real s_with_tail_bound(std::uint64_t n, const Rational& c, unsigned precision, std::uint64_t head) {
  TTQL_EXPECT(c >= 0 && c <= 1, "needs 0 <= c <= 1");
  // sum_{m=1}^{min(n,head)} R(m)^-2 by the recurrence R(m+1) = R(m) (m + c)/m, R(1) = Gamma(1+c).
  const Real cc = rational(c, precision), one = rational(1, precision);
  const Real r1 = exp(lngamma(one + cc));
  Real r = r1, sum = one / (r1 * r1);
  const std::uint64_t direct = std::min(n, head);
  for (std::uint64_t m = 1; m < direct; ++m) {
    const Rational m_q = rational_from_u64(m);
    r = r * rational((m_q + c) / m_q, precision);
    sum = sum + one / (r * r);
  }
  if (n > head) {
    const Rational two_c = 2 * c;
    const Real lower = integral_of_power(integer(head + 1, precision), integer(n + 1, precision), two_c, precision);
    const Real upper_plain = integral_of_power(integer(head, precision), integer(n, precision), two_c, precision);
    const Rational h1 = rational_from_u64(head + 1);
    const Real factor = exp(rational(2 - 2 * c, precision) * log(rational(1 + c / h1, precision)));
    const Real upper = upper_plain * factor;
    sum = sum + Real::from_endpoints(lower.lo(), upper.hi(), precision);
  }
  const Real nn = integer(n, precision);
  const Real rn2 = exp(rational(2, precision) * (lngamma(nn + cc) - lngamma(nn)));
  return rn2 * sum / (nn * nn);
}

Real harmonic_range(std::uint64_t a, std::uint64_t b, unsigned precision) {
  TTQL_EXPECT(a >= 1 && a <= b, "needs 1 <= a <= b");
  if (b - a < 100000) {
    Real sum = rational(0, precision);
    for (std::uint64_t i = a; i <= b; ++i) sum = sum + rational(1 / rational_from_u64(i), precision);
    return sum;
  }
  // H_m enclosure from Euler-Maclaurin with its remainder in (0, 1/(120 m^4)).
  auto H = [&](std::uint64_t m) {
    if (m == 0) return rational(0, precision);
    const Rational mq = rational_from_u64(m);
    const Real base = log(integer(m, precision)) + euler_gamma(precision) +
                      rational(1 / (2 * mq) - 1 / (12 * mq * mq), precision);
    const Real remainder = Real::from_endpoints(Real(Rational(0), precision).lo(),
                                                Real(1 / (120 * mq * mq * mq * mq), precision).hi(), precision);
    return base + remainder;
  };
  return H(b) - H(a - 1);
}

Real integer_power(std::uint64_t n, const Rational& c, unsigned precision) {
  if (c == 0 || n == 1) return Real(Rational(1), precision);
  if (n == 0) return Real(precision);
  if (mpz_cmp_ui(mpq_numref(c.backend().data()), 64) > 0 || mpz_cmp_ui(mpq_denref(c.backend().data()), 64) > 0)
    return exp(rational(c, precision) * log(integer(n, precision)));
  return root_of_power(static_cast<unsigned long>(n), mpz_get_ui(mpq_numref(c.backend().data())),
                       mpz_get_ui(mpq_denref(c.backend().data())), precision);
}

Rational alpha_exact(std::uint64_t n, const DiscountedRatios& ratios) {
  Rational alpha = 1;
  for (std::uint64_t i = 1; i < n; ++i) alpha *= (rational_from_u64(i) + ratios.at(i)) / (i + 1);
  return alpha;
}

Rational s_exact(std::uint64_t n, const DiscountedRatios& ratios) {
  // Direct from the definition: w_0 = 1/n, w_k = w_{k-1} (n - k + c_{n-k}) / (n - k).
  const Rational nq = rational_from_u64(n);
  Rational w = 1 / nq, s = w * w;
  for (std::uint64_t k = 1; k < n; ++k) {
    const Rational i = rational_from_u64(n - k);
    w *= (i + ratios.at(n - k)) / i;
    s += w * w;
  }
  return s;
}

}  // namespace ttql
