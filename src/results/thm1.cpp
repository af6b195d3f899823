#include "ttql/results/thm1.hpp"

namespace ttql {

Thm1Series::Thm1Series(const RateContext& k, const Rational& e1, const Rational& delta, const DiscountedRatios& ratios)
    : rhs(new_rate_series(k, "thm1", "rhs",
                          "enclosure of alpha_n E_1 + sqrt(ln(1/delta) S_n / 2), E_1 = " + to_rational_string(e1) +
                              ", delta = " + to_rational_string(delta))),
      e1_(e1),
      log_inv_delta_(log(k.q(1 / delta))) {
  rhs.claims = false;
  rhs.extra_params = Json{{"e1", to_rational_string(e1)}, {"delta", to_rational_string(delta)}};
  if (!k.constant) {
    Json cs = Json::array();
    for (const auto& x : ratios.sequence) cs.push_back(to_rational_string(x));
    rhs.extra_params["c_sequence"] = cs;
  }
}

void Thm1Series::add(const RateContext& k, const RatePoint& p) {
  const Quantity value = Quantity::of(p.alpha.real * k.q(e1_) + sqrt(log_inv_delta_ * p.s.real / k.q(2)));
  RateRow r = make_rate_row(p.n, value, value, RateTerms{{"alpha", p.alpha}, {"S", p.s}});
  r.verdict = Verdict::holds;
  rhs.rows.push_back(r);
}

}  // namespace ttql
