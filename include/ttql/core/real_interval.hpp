// Real intervals with MPFR endpoints and directed rounding: the lower end is always
// rounded down and the upper end up, so [lo, hi] encloses the exact real result.
// Used for the transcendental quantities of the rates results (exp, ln, powers, lnGamma);
// MPFR's functions are correctly rounded in each direction, unlike libm or Boost.Interval's
// transcendental policies (docs/design.md).
#pragma once
#include <gmpxx.h>
#include <mpfr.h>

#include <string>

#include "ttql/core/interval.hpp"

namespace ttql {

class Real {
 public:
  explicit Real(unsigned precision = 128);
  Real(const mpq_class& x, unsigned precision);  // [RD(x), RU(x)]
  // [RD(lo), RU(hi)]. Precondition: lo <= hi.
  static Real from_endpoints(mpfr_srcptr lo, mpfr_srcptr hi, unsigned precision);
  Real(const Real& other);
  Real& operator=(const Real& other);
  ~Real();

  unsigned precision() const { return precision_; }
  mpfr_srcptr lo() const { return lo_; }
  mpfr_srcptr hi() const { return hi_; }
  RatInterval to_rational() const;  // exact endpoints (MPFR numbers are dyadic rationals)
  bool is_positive() const;         // lo > 0
  bool is_nonnegative() const;      // lo >= 0

  friend Real operator+(const Real& a, const Real& b);
  friend Real operator-(const Real& a, const Real& b);
  friend Real operator*(const Real& a, const Real& b);
  // Precondition: b does not contain 0 (throws std::domain_error otherwise).
  friend Real operator/(const Real& a, const Real& b);

 private:
  unsigned precision_;
  mpfr_t lo_, hi_;
  friend struct RealOps;
};

// Elementary functions, each enclosing the exact image of the argument interval.
Real exp(const Real& x);
Real expm1(const Real& x);
Real log(const Real& x);                  // precondition: x > 0
Real sqrt(const Real& x);                 // precondition: x >= 0
Real pow(const Real& base, const Real& e);  // base > 0, or base = [0,0] with e >= 0 (0^0 = 1)
Real lngamma(const Real& x);              // precondition: x >= 1
Real euler_gamma(unsigned precision);     // the Euler-Mascheroni constant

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
