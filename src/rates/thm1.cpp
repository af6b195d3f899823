#include "ttql/rates/thm1.hpp"

#include "ttql/rates/rate_ranges.hpp"

namespace ttql {

Thm1Series::Thm1Series(const RateContext& k, const Rational& e1, const Rational& delta, std::uint64_t pairs,
                       const Rational& range, const DiscountedRatios& ratios)
    : rhs(new_rate_series(k, "thm1", "rhs",
                          "enclosure of alpha_n E_1 + sqrt(ln(1/delta) S_n / 2), E_1 = " + to_rational_string(e1) +
                              ", delta = " + to_rational_string(delta))),
      e1_(k.q(e1)),
      half_log_inv_delta_(log(k.q(1 / delta)) / k.q(2)),
      range_(k.q(range)),
      half_log_union_(log(k.q(2 * rational_from_u64(pairs > 0 ? pairs : 1) / delta)) / k.q(2)) {
  rhs.claims = false;
  rhs.thm1 = RateSeries::Thm1Constants{e1, delta, k.constant ? std::vector<Rational>{} : ratios.sequence, 0, 0};
  if (pairs == 0) return;
  corrected = new_rate_series(k, "thm1", "corrected",
                              "enclosure of alpha_n E_1 + range sqrt(ln(2 pairs / delta) S_n / 2) (the corrected Theorem 1), "
                              "E_1 = " + to_rational_string(e1) + ", delta = " + to_rational_string(delta) +
                                  ", pairs = |S||A| = " + std::to_string(pairs) +
                                  ", range = gamma (r_max - r_min) / (1 - gamma) = " + to_rational_string(range));
  corrected->claims = false;
  corrected->thm1 = rhs.thm1;
  corrected->thm1->pairs = pairs;
  corrected->thm1->range = range;
}

void Thm1Series::add(const RateContext&, const RatePoint& p) {
  const Real initial = p.alpha.real * e1_;
  const RateTerms terms = keeps_terms(p.n) ? RateTerms{{"alpha", p.alpha}, {"S", p.s}} : RateTerms{};
  const Quantity value = Quantity::of(initial + sqrt(half_log_inv_delta_ * p.s.real));
  add_rate_point(rhs, p, value, value, terms);
  if (!corrected) return;
  const Quantity fixed = Quantity::of(initial + range_ * sqrt(half_log_union_ * p.s.real));
  add_rate_point(*corrected, p, fixed, fixed, terms);
}

}  // namespace ttql
