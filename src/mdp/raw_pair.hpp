// A pair file as the one-pass reader met it (pair_reader.cpp), before any rule is checked:
// shapes, kinds, values in document order and the first fault of each row. The rules are
// then checked on it in the DOM reader's order (pair_rules.cpp). Private to src/mdp/.
#pragma once
#include "ttql/core/rational.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "json_cursor.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/mdp/pair_reader.hpp"

namespace ttql::raw {

using Kind = JsonValue::Kind;

struct Fault {
  std::string pointer, reason;
};
[[noreturn]] inline void raise(const Fault& f) { throw InputError(f.pointer, f.reason); }

// The exact sum of a row: in 128-bit integers over 10^19 while the entries are short
// decimals (every generated file), in GMP rationals once one is not.
class RowSum {
 public:
  void reset() {
    fast_ = 0;
    slow_ = false;
  }
  void add(const CompactRational& p, const ShortDecimal* d) {
    if (!slow_ && d && !d->negative && d->exponent <= 0) {
      const unsigned __int128 scaled = static_cast<unsigned __int128>(d->mantissa) * kPow10[19 + d->exponent];
      if (scaled <= kFastLimit - fast_) {
        fast_ += scaled;
        return;
      }
    }
    if (!slow_) {
      slow_ = true;
      sum_ = to_rational(fast_);
    }
    sum_ += p.value();
  }
  bool is_one() const { return slow_ ? sum_ == 1 : fast_ == kPow10[19]; }

 private:
  static constexpr unsigned __int128 kFastLimit = static_cast<unsigned __int128>(1) << 126;
  static inline const std::vector<unsigned __int128> kPow10 = [] {
    std::vector<unsigned __int128> p(20, 1);
    for (std::size_t k = 1; k < p.size(); ++k) p[k] = p[k - 1] * 10;
    return p;
  }();
  unsigned __int128 fast_ = 0;
  bool slow_ = false;
  Rational sum_;

  static Rational to_rational(unsigned __int128 x) {
    Integer hi(static_cast<unsigned long>(x >> 64)), lo(static_cast<unsigned long>(x));
    Integer n = hi;
    mpz_mul_2exp(n.backend().data(), n.backend().data(), 64);
    n += lo;
    Integer den;
    mpz_ui_pow_ui(den.backend().data(), 10, 19);
    Rational q(n, den);
    canonicalize(q);
    return q;
  }
};

enum class RowForm : unsigned char { dense, sparse, other };
struct RowShape {
  std::size_t length = 0;  // dense rows: entries written
  RowForm form = RowForm::other;
  bool sums_to_one = false;
};

// A first fault inside a row or a reward row, with the position (action or member) it is at.
struct PlacedFault {
  std::size_t at;
  Fault fault;
};

// An MDP object as read, before S and A are known.
struct RawMdp {
  bool present = false;
  Kind kind = Kind::null;
  std::optional<Fault> unknown_key;
  bool has_gamma = false, has_reward = false, has_transition = false;
  Rational gamma;
  std::optional<Fault> gamma_fault;
  Kind reward_kind = Kind::null, transition_kind = Kind::null;
  std::vector<Kind> reward_row_kind, block_kind;       // per state
  std::vector<std::size_t> reward_row_size, block_size;  // per state
  std::vector<Rational> rewards;                      // in document order
  std::map<std::size_t, PlacedFault> reward_faults;    // state -> first fault of its reward row
  std::vector<std::vector<Transition>> rows;           // in document order
  std::vector<RowShape> shapes;
  std::map<std::size_t, PlacedFault> row_faults;       // row -> first fault in it (member or entry index)
};

struct RawPair {
  Kind root_kind = Kind::null;
  std::optional<Fault> unknown_key;
  bool has_format = false, has_name = false;
  Kind format_kind = Kind::null, name_kind = Kind::null;
  std::string format, name;
  RawMdp source, target;
};

// The pair the raw reading describes, or the InputError of its first fault in the DOM
// reader's order (so that both readers report the same fault for the same file).
MdpPair checked_pair(RawPair& raw, const ParseOptions& options);

}  // namespace ttql::raw
