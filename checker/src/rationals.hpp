// Exact rationals held compactly: one whose numerator fits a signed and whose denominator fits
// an unsigned 64-bit word (almost every probability, reward and Q* endpoint) takes 16 bytes
// inline, with no GMP allocation; any other lives in a fallback list of mpq_class. Values are
// always in lowest terms, so two entries are equal iff their stored forms are.
#pragma once
#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace chk {

static_assert(sizeof(mp_limb_t) == 8 && sizeof(long) == 8, "an inline rational is one 64-bit limb above and below");

struct SmallRational {
  std::int64_t num;
  std::uint64_t den;
};

// A read-only GMP view of one stored rational, valid while the store and this object live and
// the object is not copied (it may point into itself).
struct RationalView {
  mp_limb_t limbs[2];
  __mpz_struct num_storage, den_storage;
  mpz_srcptr num, den;
};

class Rationals {
 public:
  void push(const mpq_class& q);  // q canonical
  void push_small(SmallRational q);                       // q canonical
  void push_copy(const Rationals& from, std::size_t i);  // from[i], in the same form
  void truncate(std::size_t n);                          // keeps the first n
  // Pushes the exact value of an input number's text ("0.1", "-2.5e-3", "1/3"); false (and
  // nothing pushed) if it is not one. The checker's only reader of input numbers (parse_number too).
  bool push_number(std::string_view text);
  std::size_t size() const { return entries_.size(); }
  void reserve(std::size_t n) { entries_.reserve(n); }
  void release() { *this = Rationals(); }  // empty, memory returned
  mpq_class operator[](std::size_t i) const;  // a copy
  void get(std::size_t i, mpq_class& out) const;  // into out, reusing its limbs
  void view(std::size_t i, RationalView& out) const;
  int sign(std::size_t i) const;
  std::optional<SmallRational> small(std::size_t i) const;  // the inline form, if held inline
  bool equal(std::size_t i, const Rationals& other, std::size_t j) const;
  bool operator==(const Rationals& other) const;
  // mpz_sizeinbase(num, 10) + mpz_sizeinbase(den, 10): the digits the pair's limit counts.
  std::size_t digits(std::size_t i) const;

 private:
  struct Entry {
    std::int64_t num;   // the numerator, or (den == 0) the index into big_
    std::uint64_t den;  // > 0 inline; 0: in big_
  };
  std::vector<Entry> entries_;
  std::vector<mpq_class> big_;
};

std::pair<mpq_class, mpq_class> min_max(const Rationals& x);  // x not empty
mpq_class max_abs(const Rationals& x);                        // 0 if empty

}  // namespace chk
