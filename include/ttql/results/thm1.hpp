// Theorem 1's right-hand side alpha_n E_1 + sqrt(ln(1/delta) S_n / 2): an enclosure per n, a
// value rather than a claim (the audit against runs compares E_n with it).
#pragma once
#include "ttql/results/rate_point.hpp"
#include "ttql/results/rates.hpp"

namespace ttql {

struct Thm1Series {
  RateSeries rhs;
  // e1 = E_1, delta = the confidence parameter; a sequence of ratios is listed in the
  // certificate so that a checker can recompute every row.
  Thm1Series(const RateContext& k, const Rational& e1, const Rational& delta, const DiscountedRatios& ratios);
  void add(const RateContext& k, const RatePoint& p);

 private:
  Rational e1_;
  Real log_inv_delta_;
};

}  // namespace ttql
