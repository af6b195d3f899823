#include "ttql/rounding.hpp"

#include <cfenv>
#include <mpfr.h>

namespace ttql {
namespace {
double to_double(const mpq_class& x, mpfr_rnd_t direction) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, x.get_mpq_t(), direction);
  // get_d rounds again only in the subnormal range; the same direction keeps the bound.
  double d = mpfr_get_d(f, direction);
  mpfr_clear(f);
  return d;
}
}  // namespace

double to_double_down(const mpq_class& x) { return to_double(x, MPFR_RNDD); }
double to_double_up(const mpq_class& x) { return to_double(x, MPFR_RNDU); }

UpwardRoundingScope::UpwardRoundingScope() : saved_(std::fegetround()) { std::fesetround(FE_UPWARD); }
UpwardRoundingScope::~UpwardRoundingScope() { std::fesetround(saved_); }

}  // namespace ttql
