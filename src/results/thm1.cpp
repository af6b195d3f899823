#include "ttql/results/thm1.hpp"

#include "ttql/results/rate_ranges.hpp"

namespace ttql {

Thm1Series::Thm1Series(const RateContext& k, const mpq_class& e1, const mpq_class& delta, const DiscountedRatios& ratios)
    : rhs(new_rate_series(k, "thm1", "rhs",
                          "enclosure of alpha_n E_1 + sqrt(ln(1/delta) S_n / 2), E_1 = " + to_rational_string(e1) +
                              ", delta = " + to_rational_string(delta))),
      e1_(k.q(e1)),
      half_log_inv_delta_(log(k.q(1 / delta)) / k.q(2)) {
  rhs.claims = false;
  rhs.extra_params = Json{{"e1", to_rational_string(e1)}, {"delta", to_rational_string(delta)}};
  if (!k.constant) {
    Json cs = Json::array();
    for (const auto& x : ratios.sequence) cs.push_back(to_rational_string(x));
    rhs.extra_params["c_sequence"] = cs;
  }
}

void Thm1Series::add(const RateContext& k, const RatePoint& p) {
  const Quantity value = Quantity::of(p.alpha.real * e1_ + sqrt(half_log_inv_delta_ * p.s.real));
  add_rate_point(rhs, p.n, value, value, keeps_terms(p.n) ? RateTerms{{"alpha", p.alpha}, {"S", p.s}} : RateTerms{});
}

}  // namespace ttql
