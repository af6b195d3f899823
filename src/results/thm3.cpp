#include "ttql/results/thm3.hpp"

namespace ttql {

Real theorem3_constant(const RateContext& k) {
  return k.q(1 + k.c) * exp((k.q(Rational(1, 2)) - log(k.q(2))) * k.cc);
}

Thm3Series::Thm3Series(const RateContext& k)
    : middle(new_rate_series(k, "thm3", "middle", "alpha_n <= (n-1)^c / n * (1+c) e^((0.5-ln 2) c)")),
      final_form(new_rate_series(k, "thm3", "final", "alpha_n <= C1 / n^(1-c), C1 = (1+c) e^((0.5-ln 2) c)")),
      C1(theorem3_constant(k)) {}

void Thm3Series::add(const RateContext& k, const RatePoint& p) {
  // The middle form's (n-1)^c, with 0^0 = 1 at n = 1.
  const Real power = pow(k.n(p.n - 1), k.cc);
  middle.rows.push_back(make_rate_row(p.n, p.alpha, k.c == 0 ? p.one_over_n : Quantity::of(power / p.nn * C1),
                                      RateTerms{{"alpha", p.alpha}, {"power", Quantity::of(power)}, {"C1", Quantity::of(C1)}}));
  final_form.rows.push_back(make_rate_row(p.n, p.alpha, k.c == 0 ? p.one_over_n : Quantity::of(C1 / pow(p.nn, k.q(1 - k.c))),
                                          RateTerms{{"alpha", p.alpha}, {"C1", Quantity::of(C1)}}));
}

}  // namespace ttql
