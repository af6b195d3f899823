#include "ttql/core/real_interval.hpp"

#include <stdexcept>

namespace ttql {

// The one place that touches the endpoints.
struct RealOps {
  static mpfr_ptr lo(Real& r) { return r.lo_; }
  static mpfr_ptr hi(Real& r) { return r.hi_; }
};

namespace {
unsigned common(const Real& a, const Real& b) { return std::max(a.precision(), b.precision()); }
using F = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
// Image of a monotone increasing function.
Real increasing(const Real& x, F f) {
  Real r(x.precision());
  f(RealOps::lo(r), x.lo(), MPFR_RNDD);
  f(RealOps::hi(r), x.hi(), MPFR_RNDU);
  return r;
}
}  // namespace

Real::Real(unsigned precision) : precision_(precision) {
  mpfr_init2(lo_, precision);
  mpfr_init2(hi_, precision);
  mpfr_set_zero(lo_, 1);
  mpfr_set_zero(hi_, 1);
}
Real::Real(const mpq_class& x, unsigned precision) : Real(precision) {
  mpfr_set_q(lo_, x.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(hi_, x.get_mpq_t(), MPFR_RNDU);
}
Real Real::from_endpoints(mpfr_srcptr lo, mpfr_srcptr hi, unsigned precision) {
  Real r(precision);
  mpfr_set(r.lo_, lo, MPFR_RNDD);
  mpfr_set(r.hi_, hi, MPFR_RNDU);
  return r;
}
Real::Real(const Real& o) : Real(o.precision_) {
  mpfr_set(lo_, o.lo_, MPFR_RNDD);
  mpfr_set(hi_, o.hi_, MPFR_RNDU);
}
Real& Real::operator=(const Real& o) {
  if (this != &o) {
    precision_ = o.precision_;
    mpfr_set_prec(lo_, precision_);
    mpfr_set_prec(hi_, precision_);
    mpfr_set(lo_, o.lo_, MPFR_RNDD);
    mpfr_set(hi_, o.hi_, MPFR_RNDU);
  }
  return *this;
}
Real::~Real() {
  mpfr_clear(lo_);
  mpfr_clear(hi_);
}

RatInterval Real::to_rational() const {
  if (!mpfr_number_p(lo_) || !mpfr_number_p(hi_)) throw std::overflow_error("interval endpoint is not finite");
  RatInterval r;
  mpfr_get_q(r.lo.get_mpq_t(), lo_);
  mpfr_get_q(r.hi.get_mpq_t(), hi_);
  return r;
}
bool Real::is_positive() const { return mpfr_sgn(lo_) > 0; }
bool Real::is_nonnegative() const { return mpfr_sgn(lo_) >= 0; }

Real operator+(const Real& a, const Real& b) {
  Real r(common(a, b));
  mpfr_add(RealOps::lo(r), a.lo(), b.lo(), MPFR_RNDD);
  mpfr_add(RealOps::hi(r), a.hi(), b.hi(), MPFR_RNDU);
  return r;
}
Real operator-(const Real& a, const Real& b) {
  Real r(common(a, b));
  mpfr_sub(RealOps::lo(r), a.lo(), b.hi(), MPFR_RNDD);
  mpfr_sub(RealOps::hi(r), a.hi(), b.lo(), MPFR_RNDU);
  return r;
}
namespace {
// min and max of op over the four endpoint pairs, each rounded in its direction.
Real corners(const Real& a, const Real& b, int (*op)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t)) {
  Real r(common(a, b));
  mpfr_t t;
  mpfr_init2(t, r.precision());
  mpfr_srcptr xs[2] = {a.lo(), a.hi()}, ys[2] = {b.lo(), b.hi()};
  bool first = true;
  for (mpfr_srcptr x : xs)
    for (mpfr_srcptr y : ys) {
      op(t, x, y, MPFR_RNDD);
      if (first || mpfr_less_p(t, r.lo())) mpfr_set(RealOps::lo(r), t, MPFR_RNDD);
      op(t, x, y, MPFR_RNDU);
      if (first || mpfr_greater_p(t, r.hi())) mpfr_set(RealOps::hi(r), t, MPFR_RNDU);
      first = false;
    }
  mpfr_clear(t);
  return r;
}
}  // namespace

Real operator*(const Real& a, const Real& b) { return corners(a, b, mpfr_mul); }
Real operator/(const Real& a, const Real& b) {
  if (mpfr_sgn(b.lo()) <= 0 && mpfr_sgn(b.hi()) >= 0) throw std::domain_error("interval division by an interval containing 0");
  return corners(a, b, mpfr_div);
}

Real exp(const Real& x) { return increasing(x, mpfr_exp); }
Real expm1(const Real& x) { return increasing(x, mpfr_expm1); }
Real log(const Real& x) {
  if (!x.is_positive()) throw std::domain_error("log of an interval not > 0");
  return increasing(x, mpfr_log);
}
Real sqrt(const Real& x) {
  if (!x.is_nonnegative()) throw std::domain_error("sqrt of an interval not >= 0");
  return increasing(x, mpfr_sqrt);
}
Real pow(const Real& base, const Real& e) {
  if (mpfr_zero_p(base.lo()) && mpfr_zero_p(base.hi())) {
    if (!e.is_nonnegative()) throw std::domain_error("0 to a negative power");
    if (e.is_positive()) return Real(base.precision());                       // 0^e = 0
    if (mpfr_zero_p(e.hi())) return Real(mpq_class(1), base.precision());     // 0^0 = 1
    throw std::domain_error("0^e with e straddling 0");
  }
  return exp(e * log(base));
}
Real lngamma(const Real& x) {
  // lnGamma is increasing on [x0, inf) with x0 = 1.4616...; on [1, x0] decreasing.
  mpfr_t one;
  mpfr_init2(one, 2);
  mpfr_set_ui(one, 1, MPFR_RNDN);
  const bool ok = mpfr_cmp(x.lo(), one) >= 0;
  mpfr_clear(one);
  if (!ok) throw std::domain_error("lngamma needs x >= 1");
  Real r(x.precision());
  const mpq_class x0_lo(14616, 10000), x0_hi(14617, 10000);  // brackets the minimiser
  int sign;
  if (mpfr_cmp_q(x.lo(), x0_hi.get_mpq_t()) >= 0) {  // increasing part
    mpfr_lgamma(RealOps::lo(r), &sign, x.lo(), MPFR_RNDD);
    mpfr_lgamma(RealOps::hi(r), &sign, x.hi(), MPFR_RNDU);
  } else if (mpfr_cmp_q(x.hi(), x0_lo.get_mpq_t()) <= 0) {  // decreasing part
    mpfr_lgamma(RealOps::lo(r), &sign, x.hi(), MPFR_RNDD);
    mpfr_lgamma(RealOps::hi(r), &sign, x.lo(), MPFR_RNDU);
  } else {  // straddles the minimum -0.1214862905...: bound below by -0.1215
    mpfr_t t;
    mpfr_init2(t, x.precision());
    mpfr_lgamma(RealOps::hi(r), &sign, x.lo(), MPFR_RNDU);
    mpfr_lgamma(t, &sign, x.hi(), MPFR_RNDU);
    mpfr_max(RealOps::hi(r), r.hi(), t, MPFR_RNDU);
    mpfr_clear(t);
    mpfr_set_q(RealOps::lo(r), mpq_class(-1215, 10000).get_mpq_t(), MPFR_RNDD);
  }
  return r;
}
WideExponentRange::WideExponentRange() : emin_(mpfr_get_emin()), emax_(mpfr_get_emax()) {
  mpfr_set_emin(mpfr_get_emin_min());
  mpfr_set_emax(mpfr_get_emax_max());
}
WideExponentRange::~WideExponentRange() {
  mpfr_set_emin(emin_);
  mpfr_set_emax(emax_);
}

Real euler_gamma(unsigned precision) {
  Real r(precision);
  mpfr_const_euler(RealOps::lo(r), MPFR_RNDD);
  mpfr_const_euler(RealOps::hi(r), MPFR_RNDU);
  return r;
}
}  // namespace ttql
