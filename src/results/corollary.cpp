#include "ttql/results/corollary.hpp"

namespace ttql {

CorollarySeries::CorollarySeries(const RateContext& k)
    : constant(new_rate_series(k, "corollary", "constant",
                               k.c < Rational(1, 2)    ? "n S_n <= e^(2c)/(1-2c)   [from Theorem 2, c < 0.5]"
                               : k.c == Rational(1, 2) ? "n S_n / (1 + ln n) <= e   [from Theorem 2, c = 0.5]"
                                                        : "n^(2-2c) S_n <= e^(2c) 2c/(2c-1)   [from Theorem 2, 0.5 < c]")) {}

void CorollarySeries::add(const RateContext& k, const RatePoint& p) {
  const Rational& c = k.c;
  Quantity scaled = Quantity::of(p.nn * p.s.real), K = k.point(1);
  if (c < Rational(1, 2)) {
    if (p.s.exact) scaled = k.point(*p.s.exact * rational_from_u64(p.n));
    if (c != 0) K = Quantity::of(k.e2c / k.q(1 - 2 * c));
  } else if (c == Rational(1, 2)) {
    scaled = Quantity::of(p.nn * p.s.real / (k.q(1) + log(p.nn)));
    K = Quantity::of(exp(k.q(1)));
  } else {
    scaled = Quantity::of(pow(p.nn, k.q(2 - 2 * c)) * p.s.real);
    K = Quantity::of(k.e2c * k.q(2 * c / (2 * c - 1)));
  }
  constant.rows.push_back(make_rate_row(p.n, scaled, K, RateTerms{{"S", p.s}}));
}

}  // namespace ttql
