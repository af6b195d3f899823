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
  Thm1Series(const RateContext& k, const mpq_class& e1, const mpq_class& delta, const DiscountedRatios& ratios);
  void add(const RateContext& k, const RatePoint& p);

 private:
  Real e1_, half_log_inv_delta_;  // E_1 and ln(1/delta)/2, enclosed once
};

}  // namespace ttql
