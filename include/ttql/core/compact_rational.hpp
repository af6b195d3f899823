// An exact rational in 16 bytes with no allocation when it is p/q in lowest terms with
// 0 <= p < 2^64 and 1 <= q < 2^64 (every probability of a generated file: a short decimal or
// a ratio of machine integers); any other value is held as a heap Rational. One GMP rational
// costs two limb allocations (about 100 bytes with the allocator's overhead), which made
// reading a large model mostly malloc and page faults.
#pragma once
#include "ttql/core/rational.hpp"

#include <concepts>
#include <cstdint>

namespace ttql {

class CompactRational {
 public:
  CompactRational() noexcept : num_(0), den_(1) {}
  CompactRational(const Rational& x);  // implicit: any exact value may become a probability; reduced
  template <std::integral T>
  CompactRational(T n) : CompactRational(n >= 0 ? from_words(static_cast<std::uint64_t>(n), 1) : CompactRational(Rational(n))) {}
  CompactRational(const CompactRational& other);
  CompactRational(CompactRational&& other) noexcept : num_(other.num_), den_(other.den_) { other.num_ = 0, other.den_ = 1; }
  CompactRational& operator=(const CompactRational& other);
  CompactRational& operator=(CompactRational&& other) noexcept;
  ~CompactRational();

  // num / den, reduced here; held small when the reduced parts fit. Precondition: den > 0.
  static CompactRational from_words(std::uint64_t num, std::uint64_t den);
  // The value of d (any sign, any exponent), without building a GMP rational when it fits.
  static CompactRational from_short_decimal(const ShortDecimal& d);

  // The representation is canonical: a value is small iff its lowest terms fit 64 bits.
  bool is_small() const noexcept { return den_ != 0; }
  std::uint64_t small_numerator() const noexcept { return num_; }    // precondition: is_small()
  std::uint64_t small_denominator() const noexcept { return den_; }  // precondition: is_small(); >= 1
  const Rational& big() const noexcept { return *big_; }             // precondition: !is_small()

  Rational value() const;  // the exact value (allocates)
  int sign() const noexcept;
  bool operator==(const CompactRational& other) const;

 private:
  union {
    std::uint64_t num_;
    Rational* big_;
  };
  std::uint64_t den_;  // 0: big_ is in use

  void release() noexcept;
};

inline int sign(const CompactRational& x) { return x.sign(); }

// Sets num, den to x's lowest-terms parts as exact doubles and returns true iff x is small
// with both parts below 2^53 (then num / den under a rounding mode is x rounded that way).
bool exact_double_parts(const CompactRational& x, double& num, double& den);
// True iff x's denominator (lowest terms) is a power of two: then x is a double when its
// parts are (see outward_from_parts).
bool denominator_is_power_of_two(const CompactRational& x);
// The double nearest to x (ties to even), like to_double_nearest(const Rational&).
double to_double_nearest(const CompactRational& x);

}  // namespace ttql
