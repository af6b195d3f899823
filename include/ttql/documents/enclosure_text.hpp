// The text of enclosure-mode endpoints q_hat 2^scale -+ radius, canonical ("P" or "P/Q" in
// lowest terms, as to_rational_string writes them) without a gcd. With q_hat = m 2^e (m odd)
// and radius = N/D in lowest terms, (m 2^e D -+ N) / D, or for e < 0 (m D -+ N 2^k) / (D 2^k),
// has no odd factor in common with its denominator (it is -+N 2^k modulo any odd divisor of
// D, and gcd(N, D) = 1): only powers of two cancel, found by a bit scan. A Q* certificate at
// 10^6 states has 8 * 10^6 endpoints; each was four rational operations and two gcds.
#pragma once
#include <string>

#include "ttql/core/rational.hpp"

namespace ttql {

class EnclosureText {
 public:
  explicit EnclosureText(const Rational& radius);  // radius >= 0, canonical
  // Appends the text of q_hat 2^scale - radius (upper = false) or + radius (upper = true).
  // Precondition: q_hat finite.
  void append(std::string& out, double q_hat, long scale, bool upper);

 private:
  Integer n_, d_, x_, den_;
  mp_bitcnt_t d_twos_ = 0;  // trailing zero bits of D
  std::string digits_;      // mpz_get_str's buffer, reused
  void append_integer(std::string& out, const Integer& z);
};

}  // namespace ttql
