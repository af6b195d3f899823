// Real intervals on Boost.Multiprecision's mpfi_float (MPFI: MPFR endpoints, the lower end
// always rounded down and the upper end up), so [lo, hi] encloses the exact real result.
// Used for the transcendental quantities of the rates results (exp, ln, powers, lnGamma);
// MPFI's functions are correctly rounded in each direction, unlike libm or Boost.Interval's
// transcendental policies (docs/design.md).
#pragma once
#include "ttql/core/rational.hpp"
#include <mpfi.h>
#include <mpfr.h>

#include <boost/multiprecision/mpfi.hpp>

#include <string>

#include "ttql/core/interval.hpp"

namespace ttql {

class Real {
 public:
  explicit Real(unsigned precision = 128);      // [0, 0]
  Real(const Rational& x, unsigned precision);  // [RD(x), RU(x)]
  // [RD(lo), RU(hi)]. Precondition: lo <= hi.
  static Real from_endpoints(mpfr_srcptr lo, mpfr_srcptr hi, unsigned precision);

  unsigned precision() const { return static_cast<unsigned>(mpfi_get_prec(data())); }
  mpfr_srcptr lo() const { return &data()->left; }
  mpfr_srcptr hi() const { return &data()->right; }
  RatInterval to_rational() const;  // exact endpoints (MPFR numbers are dyadic rationals)
  bool is_positive() const;         // lo > 0
  bool is_nonnegative() const;      // lo >= 0

  // In place, at this interval's precision, without allocating: for the sweeps' recurrences.
  Real& operator+=(const Real& b);
  Real& operator*=(const Real& b);
  Real& operator/=(const Real& b);  // precondition: b does not contain 0 (throws std::domain_error)
  Real& add_integer(unsigned long k);
  Real& divide_by_integer(unsigned long k);  // precondition: k > 0
  Real& square();
  Real& assign(const Rational& x);  // [RD(x), RU(x)] at this precision
  Real& assign_integer(unsigned long k);
  Real& join(const Real& b);  // the hull of both

  friend Real operator+(const Real& a, const Real& b);
  friend Real operator-(const Real& a, const Real& b);
  friend Real operator*(const Real& a, const Real& b);
  // Precondition: b does not contain 0 (throws std::domain_error otherwise).
  friend Real operator/(const Real& a, const Real& b);

 private:
  // Boost.Multiprecision's MPFI number: it owns the interval, copies at its precision and
  // moves without copying. Arithmetic goes through MPFI's C functions on the data, at the
  // precision we choose in bits (Boost's own operators pick a precision in decimal digits,
  // and its conversion from a rational goes through a string).
  boost::multiprecision::mpfi_float value_;
  mpfi_srcptr data() const { return value_.backend().data(); }
  mpfi_ptr data() { return value_.backend().data(); }
  friend struct RealOps;
};

// [lo, hi] as doubles, rounded outward (the lower end down, the upper end up).
struct DoubleBounds {
  double lo, hi;
};
DoubleBounds outward_doubles(const Real& x);

// Elementary functions, each enclosing the exact image of the argument interval.
Real exp(const Real& x);
Real expm1(const Real& x);
Real log(const Real& x);                  // precondition: x > 0
Real sqrt(const Real& x);                 // precondition: x >= 0
Real pow(const Real& base, const Real& e);  // base > 0, or base = [0,0] with e >= 0 (0^0 = 1)
Real lngamma(const Real& x);              // precondition: x >= 1
Real euler_gamma(unsigned precision);     // the Euler-Mascheroni constant
// [-m, m] with m >= max |x| (a remainder bounded by x's magnitude), at x's precision.
Real plus_minus(const Real& x);
// Whether the enclosures prove |x - y| <= 2^-r max(|x|, |y|) for every x in a, y in b: the two
// quantities within a relative resolution 2^-r (an undecided verdict's licence, docs/certificate-spec.md).
bool within_relative(const Real& a, const Real& b, unsigned r);
// The intersection of two enclosures of one quantity; throws std::logic_error if they are
// disjoint (then one of the two methods is wrong).
Real intersect(const Real& a, const Real& b);

// While alive, this thread's MPFR exponent range is the widest MPFR supports (binary
// exponents up to about +-2^62), so that quantities like (n-1)^c or e^(2c) for large c
// neither overflow to infinity nor underflow; the previous range is restored on exit.
// Numbers created inside must not be used after it ends (they may lie outside the range).
class WideExponentRange {
 public:
  WideExponentRange();
  ~WideExponentRange();
  WideExponentRange(const WideExponentRange&) = delete;
  WideExponentRange& operator=(const WideExponentRange&) = delete;

 private:
  mpfr_exp_t emin_, emax_;
};

}  // namespace ttql
