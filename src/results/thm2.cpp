#include "ttql/results/thm2.hpp"

namespace ttql {

Thm2Series::Thm2Series(const RateContext& k)
    : printed(new_rate_series(k, "thm2", "printed",
                              k.c == Rational(1, 2)
                                  ? "S_n <= (n-2)^(2c) / n^2 * e^(2c) (1 + ln n)   [c = 0.5]"
                                  : "S_n <= e^(2c) / n^(2-2c) * (n^(1-2c)/(1-2c) - 1/(1-2c) + 1)   [c != 0.5]")),
      intermediate(new_rate_series(k, "thm2", "intermediate", "S_n <= (n-2)^(2c) / n^2 * e^(2c) * sum_{t=1}^{n} t^(-2c)")) {}

void Thm2Series::add(const RateContext& k, const RatePoint& p) {
  const Rational& c = k.c;
  // As printed. At c = 1/2 its (n-2)^(2c) = n - 2 is an integer power, defined at n = 1 too
  // (-1, so the bound is -e there).
  Quantity bound = p.one_over_n;
  if (c == Rational(1, 2)) {
    bound = Quantity::of(k.q(rational_from_u64(p.n) - 2) / (p.nn * p.nn) * k.e2c * (k.q(1) + log(p.nn)));
  } else if (c != 0) {
    const Real t = k.q(1 - 2 * c);
    bound = Quantity::of(k.e2c / pow(p.nn, k.q(2 - 2 * c)) * ((pow(p.nn, t) - k.q(1)) / t + k.q(1)));
  }
  printed.rows.push_back(make_rate_row(p.n, p.s, bound, RateTerms{{"S", p.s}}));

  const Rational two_c = 2 * c;
  const bool integer_power = denominator(two_c) == 1;
  if (p.n < 2 && !integer_power) {
    intermediate.outside_domain.push_back(p.n);
    return;
  }
  Quantity b = p.one_over_n;
  if (c != 0) {
    const Real base_power = p.n >= 2 ? pow(p.n == 2 ? Real(k.p) : k.n(p.n - 2), k.q(two_c))
                                     : k.q(mpz_even_p(mpq_numref(two_c.backend().data())) ? 1 : -1);
    b = Quantity::of(base_power / (p.nn * p.nn) * k.e2c * *p.power_sum);
  }
  intermediate.rows.push_back(make_rate_row(p.n, p.s, b, RateTerms{{"S", p.s}, {"power_sum", Quantity::of(*p.power_sum)}}));
}

}  // namespace ttql
