// The rates checks' interval (verify_rates.cpp): [lo, hi] in MPFR with lo rounded down and hi
// up. In a header of its own so that a test can hold it against exact rationals.
#pragma once
#include <gmpxx.h>
#include <mpfr.h>

namespace chk {

struct Iv {
  mpfr_t lo, hi;
  Iv(const mpq_class& x, mpfr_prec_t p) {
    mpfr_inits2(p, lo, hi, nullptr);
    mpfr_set_q(lo, x.get_mpq_t(), MPFR_RNDD), mpfr_set_q(hi, x.get_mpq_t(), MPFR_RNDU);
  }
  explicit Iv(mpfr_prec_t p) { mpfr_inits2(p, lo, hi, nullptr), mpfr_set_zero(lo, 1), mpfr_set_zero(hi, 1); }
  Iv(const Iv& o) : Iv(mpfr_get_prec(o.lo)) { *this = o; }
  Iv& operator=(const Iv& o) { return mpfr_set(lo, o.lo, MPFR_RNDD), mpfr_set(hi, o.hi, MPFR_RNDU), *this; }
  ~Iv() { mpfr_clears(lo, hi, nullptr); }
  mpfr_prec_t prec() const { return mpfr_get_prec(lo); }
  void scale(const mpz_class& num, const mpz_class& den) {  // *= num / den, both positive
    mpfr_mul_z(lo, lo, num.get_mpz_t(), MPFR_RNDD), mpfr_div_z(lo, lo, den.get_mpz_t(), MPFR_RNDD);
    mpfr_mul_z(hi, hi, num.get_mpz_t(), MPFR_RNDU), mpfr_div_z(hi, hi, den.get_mpz_t(), MPFR_RNDU);
  }
};

}  // namespace chk
