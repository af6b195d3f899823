#include "ttql/results/rates_endpoints.hpp"

#include <algorithm>
#include <stdexcept>

namespace ttql {
namespace {

bool below_range(mpfr_srcptr t) {  // |t| < 2^-kEndpointRange
  return mpfr_zero_p(t) || mpfr_get_exp(t) <= -kEndpointRange;
}

// x * 2^-scale rounded in direction rnd (MPFR_RNDD for a lower end, MPFR_RNDU for an upper
// end) to kPrintedBits bits; a magnitude below 2^-kEndpointRange goes outward to 0 or to
// +-2^-kEndpointRange, whichever lies on the far side of x.
mpq_class round_endpoint(mpfr_srcptr x, mpfr_rnd_t rnd, std::uint64_t scale) {
  const WideExponentRange wide;  // x may be huge or tiny; so may x * 2^-scale
  mpfr_t t;
  mpfr_init2(t, kPrintedBits);
  mpfr_div_2ui(t, x, scale, rnd);
  const int sign = mpfr_sgn(x);
  if (below_range(t)) {
    const bool away = rnd == MPFR_RNDD ? sign < 0 : sign > 0;  // 0 would lie on the wrong side of x
    if (away) mpfr_set_si_2exp(t, rnd == MPFR_RNDD ? -1 : 1, -kEndpointRange, MPFR_RNDN);  // exact
    else mpfr_set_zero(t, 1);
  } else if (mpfr_get_exp(t) > kEndpointRange + 1) {
    mpfr_clear(t);
    throw std::logic_error("rates endpoint above 2^1025 after scaling");
  }
  mpq_class q;
  mpfr_get_q(q.get_mpq_t(), t);
  mpfr_clear(t);
  return q;
}

// x itself when it fits the bound, else its outward rounding in direction rnd.
mpq_class bounded(const mpq_class& x, mpfr_rnd_t rnd) {
  if (fits_endpoint_bound(x)) return x;
  mpfr_t t;
  mpfr_init2(t, kPrintedBits);
  mpfr_set_q(t, x.get_mpq_t(), rnd);
  mpq_class q = round_endpoint(t, rnd, 0);
  mpfr_clear(t);
  return q;
}

}  // namespace

bool fits_endpoint_bound(const mpq_class& x) {
  return mpz_sizeinbase(x.get_num_mpz_t(), 2) <= kEndpointBits && mpz_sizeinbase(x.get_den_mpz_t(), 2) <= kEndpointBits;
}

std::uint64_t row_scale(std::initializer_list<const Quantity*> sides) {
  mpfr_exp_t largest = 0;
  bool any = false;
  for (const Quantity* q : sides)
    for (mpfr_srcptr x : {q->real.lo(), q->real.hi()}) {
      if (!mpfr_number_p(x)) throw std::logic_error("a rates quantity left MPFR's exponent range");
      if (mpfr_zero_p(x)) continue;
      largest = any ? std::max(largest, mpfr_get_exp(x)) : mpfr_get_exp(x);  // |x| < 2^exp
      any = true;
    }
  if (!any || largest <= kEndpointRange) return 0;
  return static_cast<std::uint64_t>(largest - 1);  // the largest lands in [1, 2)
}

RatInterval bounded_enclosure(const Quantity& q, std::uint64_t scale) {
  if (q.exact && scale <= kEndpointBits) {
    mpq_class t;
    mpq_div_2exp(t.get_mpq_t(), q.exact->get_mpq_t(), static_cast<mp_bitcnt_t>(scale));
    if (fits_endpoint_bound(t)) return RatInterval::point(t);
  }
  return RatInterval{round_endpoint(q.real.lo(), MPFR_RNDD, scale), round_endpoint(q.real.hi(), MPFR_RNDU, scale)};
}

RatInterval rescale_bounded(const RatInterval& e, std::uint64_t extra) {
  if (extra == 0) return e;
  // Beyond this shift every endpoint of the bound lies below 2^-kEndpointRange.
  constexpr std::uint64_t kFlushShift = 2 * kEndpointBits + 8;
  auto shifted = [&](const mpq_class& x, mpfr_rnd_t rnd) {
    if (extra > kFlushShift) {
      const bool away = rnd == MPFR_RNDD ? sgn(x) < 0 : sgn(x) > 0;
      mpq_class tiny;
      mpq_div_2exp(tiny.get_mpq_t(), mpq_class(1).get_mpq_t(), kEndpointRange);
      return away ? mpq_class(rnd == MPFR_RNDD ? -tiny : tiny) : mpq_class(0);
    }
    mpq_class t;
    mpq_div_2exp(t.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(extra));
    return bounded(t, rnd);
  };
  return RatInterval{shifted(e.lo, MPFR_RNDD), shifted(e.hi, MPFR_RNDU)};
}

}  // namespace ttql
