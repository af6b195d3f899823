#include "ttql/documents/enclosure_text.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace ttql {

EnclosureText::EnclosureText(const Rational& radius) {
  mpz_set(n_.backend().data(), mpq_numref(radius.backend().data()));
  mpz_set(d_.backend().data(), mpq_denref(radius.backend().data()));
  d_twos_ = mpz_scan1(d_.backend().data(), 0);
}

void EnclosureText::append_integer(std::string& out, const Integer& z) {
  digits_.resize(mpz_sizeinbase(z.backend().data(), 10) + 2);
  mpz_get_str(digits_.data(), 10, z.backend().data());
  out.append(digits_.data(), std::strlen(digits_.data()));
}

void EnclosureText::append(std::string& out, double q_hat, long scale, bool upper) {
  if (!std::isfinite(q_hat)) throw std::logic_error("EnclosureText: a non-finite centre");
  // q_hat = m 2^e with m an odd integer below 2^53 (or q_hat = 0)
  std::int64_t m = 0;
  long e = 0;
  if (q_hat != 0) {
    int exponent;
    const double fraction = std::frexp(q_hat, &exponent);          // in [0.5, 1)
    m = static_cast<std::int64_t>(std::ldexp(fraction, 53));       // exact: 53 bits
    const int twos = std::countr_zero(static_cast<std::uint64_t>(m < 0 ? -m : m));
    m >>= twos;                                                    // exact: those bits are zero
    e = static_cast<long>(exponent) - 53 + twos + scale;
  }
  mpz_ptr x = x_.backend().data(), den = den_.backend().data();
  mpz_srcptr n = n_.backend().data(), d = d_.backend().data();
  mpz_set_si(x, static_cast<long>(m));
  if (e >= 0) {  // (m 2^e D -+ N) / D: already in lowest terms
    mpz_mul_2exp(x, x, static_cast<mp_bitcnt_t>(e));
    mpz_mul(x, x, d);
    (upper ? mpz_add : mpz_sub)(x, x, n);
    mpz_set(den, d);
  } else {  // (m D -+ N 2^k) / (D 2^k): cancel the common powers of two
    const auto k = static_cast<mp_bitcnt_t>(-e);
    mpz_mul(x, x, d);
    mpz_mul_2exp(den, n, k);  // den holds N 2^k for a moment
    (upper ? mpz_add : mpz_sub)(x, x, den);
    if (mpz_sgn(x) == 0) {
      out += '0';
      return;
    }
    const mp_bitcnt_t cancel = std::min(mpz_scan1(x, 0), k + d_twos_);
    mpz_tdiv_q_2exp(x, x, cancel);  // exact
    if (cancel <= k) mpz_mul_2exp(den, d, k - cancel);
    else mpz_tdiv_q_2exp(den, d, cancel - k);
  }
  append_integer(out, x_);
  if (mpz_cmp_ui(den, 1) != 0) {
    out += '/';
    append_integer(out, den_);
  }
}

}  // namespace ttql
