#include "ttql/core/real_hull.hpp"

namespace ttql {

RealHull::RealHull(const Real& first) {
  const auto p = static_cast<mpfr_prec_t>(first.precision());
  mpfr_inits2(p, lo_, hi_, nullptr);
  for (auto& x : scratch_) mpfr_init2(x, 64);
  mpfr_set(lo_, first.lo(), MPFR_RNDD), mpfr_set(hi_, first.hi(), MPFR_RNDU);
}

RealHull::~RealHull() { mpfr_clears(lo_, hi_, scratch_[0], scratch_[1], scratch_[2], scratch_[3], nullptr); }

void RealHull::include(const Real& x) {
  if (mpfr_less_p(x.lo(), lo_)) mpfr_set(lo_, x.lo(), MPFR_RNDD);
  if (mpfr_greater_p(x.hi(), hi_)) mpfr_set(hi_, x.hi(), MPFR_RNDU);
}

bool RealHull::stays_narrow_with(const Real& x, unsigned shift) const {
  mpfr_ptr lo = scratch_[0], hi = scratch_[1], width = scratch_[2], limit = scratch_[3];
  mpfr_min(lo, lo_, x.lo(), MPFR_RNDD), mpfr_max(hi, hi_, x.hi(), MPFR_RNDU);
  mpfr_sub(width, hi, lo, MPFR_RNDU);
  mpfr_abs(limit, mpfr_cmpabs(hi, lo) >= 0 ? hi : lo, MPFR_RNDD);
  mpfr_div_2ui(limit, limit, shift, MPFR_RNDD);
  return mpfr_lessequal_p(width, limit);
}

Real RealHull::value(unsigned precision) const { return Real::from_endpoints(lo_, hi_, precision); }

Real root_of_power(unsigned long n, unsigned long a, unsigned long b, unsigned precision) {
  mpfr_t lo, hi;
  mpfr_inits2(static_cast<mpfr_prec_t>(precision), lo, hi, nullptr);
  for (auto [x, rnd] : {std::pair{lo, MPFR_RNDD}, {hi, MPFR_RNDU}}) {
    mpfr_set_ui(x, n, rnd);
    mpfr_pow_ui(x, x, a, rnd);
    mpfr_rootn_ui(x, x, b, rnd);
  }
  Real r = Real::from_endpoints(lo, hi, precision);
  mpfr_clears(lo, hi, nullptr);
  return r;
}

}  // namespace ttql
