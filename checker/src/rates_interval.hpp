// The checker's interval (rule 13's rates, rule 14's binomial tails): an MPFI interval, whose
// operations round outward, with its MPFR endpoints lo and hi. In a header of its own so that a
// test can hold it against exact rationals.
#pragma once
#include <gmpxx.h>
#include <mpfi.h>

namespace chk {

struct Iv {
  mpfi_t v;
  mpfr_ptr const lo = &v->left, hi = &v->right;
  Iv(const mpq_class& x, mpfr_prec_t p) { mpfi_init2(v, p), mpfi_set_q(v, x.get_mpq_t()); }
  explicit Iv(mpfr_prec_t p) { mpfi_init2(v, p), mpfi_set_ui(v, 0); }
  Iv(const Iv& o) : Iv(o.prec()) { mpfi_set(v, o.v); }
  Iv& operator=(const Iv& o) { return mpfi_set(v, o.v), *this; }
  ~Iv() { mpfi_clear(v); }
  mpfr_prec_t prec() const { return mpfi_get_prec(v); }
};

}  // namespace chk
