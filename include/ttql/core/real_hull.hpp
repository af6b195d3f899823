// The hull of real enclosures added one at a time (a range row's lhs or rhs over its n),
// kept in MPFR with outward rounding, so that no rational is built per n.
#pragma once
#include <mpfr.h>

#include "ttql/core/real_interval.hpp"

namespace ttql {

class RealHull {
 public:
  // The hull of `first` alone, at first's precision.
  explicit RealHull(const Real& first);
  RealHull(const RealHull&) = delete;
  RealHull& operator=(const RealHull&) = delete;
  ~RealHull();

  // Grows the hull to contain x.
  void include(const Real& x);
  // Whether the hull with x included would be no wider than 2^-shift of its largest magnitude
  // (rounded against the answer "yes"): a choice of where to end a range of values, no claim.
  bool stays_narrow_with(const Real& x, unsigned shift) const;
  // The hull as an interval at `precision` (>= the precision it was built at).
  Real value(unsigned precision) const;

 private:
  mpfr_t lo_, hi_;
  mutable mpfr_t scratch_[4];  // for stays_narrow_with, allocated once
};

// n^(a/b) for b >= 1, enclosed by rounding n^a and its b-th root down and up (both maps are
// increasing): one correctly rounded root instead of an exp and a log.
Real root_of_power(unsigned long n, unsigned long a, unsigned long b, unsigned precision);

}  // namespace ttql
