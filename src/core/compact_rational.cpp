#include "ttql/core/compact_rational.hpp"

#include <bit>
#include <memory>
#include <numeric>

#include "ttql/core/rounding.hpp"

namespace ttql {

namespace {
constexpr std::uint64_t kTwoTo53 = std::uint64_t{1} << 53;
bool fits_words(const Rational& x) {
  return mpz_sgn(mpq_numref(x.backend().data())) >= 0 && mpz_fits_ulong_p(mpq_numref(x.backend().data())) &&
         mpz_fits_ulong_p(mpq_denref(x.backend().data()));
}
}  // namespace

CompactRational::CompactRational(const Rational& x) : num_(0), den_(1) {
  static_assert(sizeof(unsigned long) == sizeof(std::uint64_t));
  // Reduced here too, so that a Rational built from "P/Q" text without canonicalize still
  // gets the canonical form that operator== relies on.
  if (fits_words(x) && mpz_sgn(mpq_denref(x.backend().data())) > 0) {
    *this = from_words(mpz_get_ui(mpq_numref(x.backend().data())), mpz_get_ui(mpq_denref(x.backend().data())));
    return;
  }
  auto copy = std::make_unique<Rational>(x);
  canonicalize(*copy);
  if (fits_words(*copy)) {
    num_ = mpz_get_ui(mpq_numref(copy->backend().data())), den_ = mpz_get_ui(mpq_denref(copy->backend().data()));
  } else {
    big_ = copy.release();
    den_ = 0;
  }
}

CompactRational::CompactRational(const CompactRational& other) : den_(other.den_) {
  if (other.is_small()) num_ = other.num_;
  else big_ = new Rational(*other.big_);
}

CompactRational& CompactRational::operator=(const CompactRational& other) {
  if (this != &other) *this = CompactRational(other);
  return *this;
}

CompactRational& CompactRational::operator=(CompactRational&& other) noexcept {
  if (this != &other) {
    release();
    num_ = other.num_, den_ = other.den_;
    other.num_ = 0, other.den_ = 1;
  }
  return *this;
}

CompactRational::~CompactRational() { release(); }

void CompactRational::release() noexcept {
  if (!is_small()) delete big_;
  num_ = 0, den_ = 1;
}

CompactRational CompactRational::from_words(std::uint64_t num, std::uint64_t den) {
  const std::uint64_t g = std::gcd(num, den);
  CompactRational x;
  x.num_ = num / g, x.den_ = den / g;
  return x;
}

CompactRational CompactRational::from_short_decimal(const ShortDecimal& d) {
  if (!d.negative || d.mantissa == 0) {
    if (d.exponent <= 0) {
      // mantissa / (2^k 5^k): cancel the common factors 2 and 5 without a gcd.
      std::uint64_t num = d.mantissa, den = 1;
      const int k = -d.exponent;
      int twos = 0, fives = 0;
      if (num == 0) return CompactRational();
      while (twos < k && num % 2 == 0) num /= 2, ++twos;
      while (fives < k && num % 5 == 0) num /= 5, ++fives;
      for (int j = twos; j < k; ++j) den *= 2;
      for (int j = fives; j < k; ++j) den *= 5;
      CompactRational x;
      x.num_ = num, x.den_ = den;
      return x;
    }
    std::uint64_t num = d.mantissa;
    bool fits = true;
    for (int j = 0; j < d.exponent && fits; ++j) fits = !__builtin_mul_overflow(num, 10, &num);
    if (fits) return from_words(num, 1);
  }
  Rational q;
  assign_short_decimal(q, d);
  return CompactRational(q);
}

Rational CompactRational::value() const {
  if (!is_small()) return *big_;
  Rational q;
  mpz_set_ui(mpq_numref(q.backend().data()), num_);
  mpz_set_ui(mpq_denref(q.backend().data()), den_);
  return q;  // canonical: the small form is in lowest terms
}

int CompactRational::sign() const noexcept {
  if (is_small()) return num_ != 0;
  return mpq_sgn(big_->backend().data());
}

bool CompactRational::operator==(const CompactRational& other) const {
  if (is_small() != other.is_small()) return false;  // canonical forms
  if (is_small()) return num_ == other.num_ && den_ == other.den_;
  return *big_ == *other.big_;
}

bool exact_double_parts(const CompactRational& x, double& num, double& den) {
  if (!x.is_small()) return exact_double_parts(x.big(), num, den);
  if (x.small_numerator() >= kTwoTo53 || x.small_denominator() >= kTwoTo53) return false;
  num = static_cast<double>(x.small_numerator());  // exact: below 2^53
  den = static_cast<double>(x.small_denominator());
  return true;
}

bool denominator_is_power_of_two(const CompactRational& x) {
  if (x.is_small()) return std::has_single_bit(x.small_denominator());
  mpz_srcptr d = mpq_denref(x.big().backend().data());
  return mpz_scan1(d, 0) + 1 == mpz_sizeinbase(d, 2);
}

double to_double_nearest(const CompactRational& x) {
  double n, d;
  return exact_double_parts(x, n, d) ? divide_nearest(n, d) : to_double_nearest(x.value());
}

}  // namespace ttql
