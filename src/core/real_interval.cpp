#include "ttql/core/real_interval.hpp"

#include <algorithm>
#include <stdexcept>

namespace ttql {

// The one place that touches the endpoints.
struct RealOps {
  static mpfi_ptr data(Real& r) { return r.data(); }
  static mpfi_srcptr data(const Real& r) { return r.data(); }
  static mpfr_ptr lo(Real& r) { return &r.data()->left; }
  static mpfr_ptr hi(Real& r) { return &r.data()->right; }
};

namespace {
unsigned common(const Real& a, const Real& b) { return std::max(a.precision(), b.precision()); }
// Image of a monotone increasing function, by MPFI.
Real increasing(const Real& x, int (*f)(mpfi_ptr, mpfi_srcptr)) {
  Real r(x.precision());
  f(RealOps::data(r), RealOps::data(x));
  return r;
}
}  // namespace

Real::Real(unsigned precision) {
  mpfi_set_prec(data(), precision);
  mpfi_set_ui(data(), 0);
}
Real::Real(const Rational& x, unsigned precision) : Real(precision) { mpfi_set_q(data(), x.backend().data()); }
Real Real::from_endpoints(mpfr_srcptr lo, mpfr_srcptr hi, unsigned precision) {
  Real r(precision);
  mpfi_interv_fr(r.data(), lo, hi);
  return r;
}

RatInterval Real::to_rational() const {
  if (!mpfr_number_p(lo()) || !mpfr_number_p(hi())) throw std::overflow_error("interval endpoint is not finite");
  RatInterval r;
  mpfr_get_q(r.lo.backend().data(), lo());
  mpfr_get_q(r.hi.backend().data(), hi());
  return r;
}
bool Real::is_positive() const { return mpfr_sgn(lo()) > 0; }
bool Real::is_nonnegative() const { return mpfr_sgn(lo()) >= 0; }

namespace {
void require_nonzero(const Real& b) {
  if (mpfr_sgn(b.lo()) <= 0 && mpfr_sgn(b.hi()) >= 0) throw std::domain_error("interval division by an interval containing 0");
}
}  // namespace

Real& Real::operator+=(const Real& b) {
  mpfi_add(data(), data(), b.data());
  return *this;
}
Real& Real::operator*=(const Real& b) {
  mpfi_mul(data(), data(), b.data());
  return *this;
}
Real& Real::operator/=(const Real& b) {
  require_nonzero(b);
  mpfi_div(data(), data(), b.data());
  return *this;
}
Real& Real::add_integer(unsigned long k) {
  mpfi_add_ui(data(), data(), k);
  return *this;
}
Real& Real::divide_by_integer(unsigned long k) {
  if (k == 0) throw std::domain_error("interval division by 0");
  mpfi_div_ui(data(), data(), k);
  return *this;
}
Real& Real::square() {
  mpfi_sqr(data(), data());
  return *this;
}
Real& Real::assign(const Rational& x) {
  mpfi_set_q(data(), x.backend().data());
  return *this;
}
Real& Real::join(const Real& b) {
  mpfi_union(data(), data(), b.data());
  return *this;
}
Real& Real::assign_integer(unsigned long k) {
  mpfi_set_ui(data(), k);
  return *this;
}

Real operator+(const Real& a, const Real& b) {
  Real r(common(a, b));
  mpfi_add(RealOps::data(r), a.data(), b.data());
  return r;
}
Real operator-(const Real& a, const Real& b) {
  Real r(common(a, b));
  mpfi_sub(RealOps::data(r), a.data(), b.data());
  return r;
}
Real operator*(const Real& a, const Real& b) {
  Real r(common(a, b));
  mpfi_mul(RealOps::data(r), a.data(), b.data());
  return r;
}
Real operator/(const Real& a, const Real& b) {
  require_nonzero(b);
  Real r(common(a, b));
  mpfi_div(RealOps::data(r), a.data(), b.data());
  return r;
}

DoubleBounds outward_doubles(const Real& x) { return {mpfr_get_d(x.lo(), MPFR_RNDD), mpfr_get_d(x.hi(), MPFR_RNDU)}; }

Real exp(const Real& x) { return increasing(x, mpfi_exp); }
Real expm1(const Real& x) { return increasing(x, mpfi_expm1); }
Real log(const Real& x) {
  if (!x.is_positive()) throw std::domain_error("log of an interval not > 0");
  return increasing(x, mpfi_log);
}
Real sqrt(const Real& x) {
  if (!x.is_nonnegative()) throw std::domain_error("sqrt of an interval not >= 0");
  return increasing(x, mpfi_sqrt);
}
Real pow(const Real& base, const Real& e) {
  if (mpfr_zero_p(base.lo()) && mpfr_zero_p(base.hi())) {
    if (!e.is_nonnegative()) throw std::domain_error("0 to a negative power");
    if (e.is_positive()) return Real(base.precision());                       // 0^e = 0
    if (mpfr_zero_p(e.hi())) return Real(Rational(1), base.precision());     // 0^0 = 1
    throw std::domain_error("0^e with e straddling 0");
  }
  return exp(e * log(base));
}
// MPFI has no lnGamma: its enclosure from MPFR's correctly rounded lgamma at the endpoints.
Real lngamma(const Real& x) {
  // lnGamma is increasing on [x0, inf) with x0 = 1.4616...; on [1, x0] decreasing.
  mpfr_t one;
  mpfr_init2(one, 2);
  mpfr_set_ui(one, 1, MPFR_RNDN);
  const bool ok = mpfr_cmp(x.lo(), one) >= 0;
  mpfr_clear(one);
  if (!ok) throw std::domain_error("lngamma needs x >= 1");
  Real r(x.precision());
  const Rational x0_lo(14616, 10000), x0_hi(14617, 10000);  // brackets the minimiser
  int sign;
  if (mpfr_cmp_q(x.lo(), x0_hi.backend().data()) >= 0) {  // increasing part
    mpfr_lgamma(RealOps::lo(r), &sign, x.lo(), MPFR_RNDD);
    mpfr_lgamma(RealOps::hi(r), &sign, x.hi(), MPFR_RNDU);
  } else if (mpfr_cmp_q(x.hi(), x0_lo.backend().data()) <= 0) {  // decreasing part
    mpfr_lgamma(RealOps::lo(r), &sign, x.hi(), MPFR_RNDD);
    mpfr_lgamma(RealOps::hi(r), &sign, x.lo(), MPFR_RNDU);
  } else {  // straddles the minimum -0.1214862905...: bound below by -0.1215
    mpfr_t t;
    mpfr_init2(t, x.precision());
    mpfr_lgamma(RealOps::hi(r), &sign, x.lo(), MPFR_RNDU);
    mpfr_lgamma(t, &sign, x.hi(), MPFR_RNDU);
    mpfr_max(RealOps::hi(r), r.hi(), t, MPFR_RNDU);
    mpfr_clear(t);
    mpfr_set_q(RealOps::lo(r), Rational(-1215, 10000).backend().data(), MPFR_RNDD);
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

Real plus_minus(const Real& x) {
  Real r(x.precision());
  mpfi_mag(RealOps::hi(r), RealOps::data(x));  // rounded up
  mpfr_neg(RealOps::lo(r), r.hi(), MPFR_RNDD);   // exact
  return r;
}
Real intersect(const Real& a, const Real& b) {
  Real r(common(a, b));
  mpfi_intersect(RealOps::data(r), RealOps::data(a), RealOps::data(b));
  if (mpfi_is_empty(RealOps::data(r)) || mpfi_nan_p(RealOps::data(r)))
    throw std::logic_error("two enclosures of one quantity are disjoint");
  return r;
}

Real euler_gamma(unsigned precision) {
  Real r(precision);
  mpfi_const_euler(RealOps::data(r));
  return r;
}
bool within_relative(const Real& a, const Real& b, unsigned r) {
  const unsigned bits = std::max(a.precision(), b.precision());
  mpfr_t d, e, m, k;
  mpfr_inits2(bits, d, e, m, k, nullptr);
  mpfr_sub(d, a.hi(), b.lo(), MPFR_RNDU), mpfr_sub(e, b.hi(), a.lo(), MPFR_RNDU);
  mpfr_max(d, d, e, MPFR_RNDU);  // >= |x - y| for every x in a, y in b
  mpfr_set_zero(m, 1);
  for (const Real* q : {&a, &b}) {  // m <= max(|x|, |y|)
    if (mpfr_sgn(q->lo()) > 0) mpfr_max(m, m, q->lo(), MPFR_RNDD);
    else if (mpfr_sgn(q->hi()) < 0) mpfr_neg(k, q->hi(), MPFR_RNDD), mpfr_max(m, m, k, MPFR_RNDD);
  }
  mpfr_div_2ui(m, m, r, MPFR_RNDD);
  const bool within = mpfr_lessequal_p(d, m);
  mpfr_clears(d, e, m, k, nullptr);
  return within;
}

}  // namespace ttql
