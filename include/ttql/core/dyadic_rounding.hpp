// Outward rounding of reals and rationals to short dyadic rationals: what bounds the size of
// every endpoint a certificate prints (results/rates_endpoints.hpp).
#pragma once
#include "ttql/core/rational.hpp"
#include <mpfr.h>

#include <cstdint>

#include "ttql/core/rational.hpp"

namespace ttql {

// x * 2^-shift rounded `direction` (down for a lower end, up for an upper end; not nearest)
// to `bits` bits. A magnitude below 2^-range goes outward to 0 or to +-2^-range, whichever
// lies on the far side of x. Throws std::logic_error if the result reaches 2^(range + 1).
Rational round_scaled(mpfr_srcptr x, Rounding direction, std::uint64_t shift, unsigned bits, long range);

// The same for a rational x and no shift.
Rational round_rational(const Rational& x, Rounding direction, unsigned bits, long range);

// The magnitude just below which round_scaled flushes, as the endpoint it flushes to:
// -2^-range (down, x < 0), 2^-range (up, x > 0), else 0.
Rational flushed_endpoint(int sign_of_x, Rounding direction, long range);

}  // namespace ttql
