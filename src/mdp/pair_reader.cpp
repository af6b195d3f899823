// The one-pass reader. It reads the text in document order into the final rows and rewards,
// noting each fault where it is met, and then checks the rules in the DOM reader's order
// (tests/oracle/dom_pair_reader.cpp), so that the first fault reported is the one that
// oracle, parse_mdp_pair, reports,
// whatever the order of keys in the file (the target may come before the source, the
// transitions before the rewards that give S and A). Only JSON syntax errors are thrown at
// once: read_json_strict rejects them before any rule is checked.
#include "ttql/mdp/pair_reader.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include "raw_pair.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {
namespace {

using namespace raw;

std::string unknown_key_reason(std::string_view key, std::initializer_list<const char*> allowed) {
  const std::string near = nearest_key(key, allowed);
  return "unknown key " + quote_text(key) + (near.empty() ? "" : " (did you mean \"" + near + "\"?)");
}

// A state key in canonical decimal, below 10^18 (parse_state_key in mdp.cpp).
bool canonical_state_key(std::string_view key, std::size_t& value) {
  if (key.empty() || key.size() > 18 || (key.size() > 1 && key[0] == '0')) return false;
  value = 0;
  for (char c : key) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + static_cast<std::size_t>(c - '0');
  }
  return true;
}

class PairParser {
 public:
  explicit PairParser(std::string_view text) : c_(text) {}

  RawPair read() {
    RawPair raw;
    raw.root_kind = c_.peek();
    if (raw.root_kind != Kind::object) {
      c_.skip();
    } else {
      c_.open_object();
      std::string_view key;
      while (c_.next_member(key)) {
        if (key == "format") read_text(raw.has_format, raw.format_kind, raw.format);
        else if (key == "name") read_text(raw.has_name, raw.name_kind, raw.name);
        else if (key == "source") read_mdp(raw.source, "/source");
        else if (key == "target") read_mdp(raw.target, "/target");
        else unknown(raw.unknown_key, "", key, {"format", "name", "source", "target"});
      }
    }
    c_.finish();
    return raw;
  }

 private:
  JsonCursor c_;
  std::string scratch_;
  RowSum sum_;
  // Rows are reserved at the last row's size, so a row is one allocation.
  std::size_t row_hint_ = 0;

  void unknown(std::optional<Fault>& slot, const std::string& ptr, std::string_view key,
               std::initializer_list<const char*> allowed) {
    if (!slot) slot = Fault{pointer_append(ptr, std::string(key)), unknown_key_reason(key, allowed)};
    c_.skip();
  }

  void read_text(bool& present, Kind& kind, std::string& text) {
    present = true;
    kind = c_.peek();
    if (kind == Kind::string) text = c_.string(scratch_);
    else c_.skip();
  }

  // The next value's text if it is a number or a string; on another kind returns false with
  // `reason`. The value is consumed either way.
  bool number_text(std::string_view& text, std::string& reason) {
    const Kind kind = c_.peek();
    if (kind == Kind::number) text = c_.number();
    else if (kind == Kind::string) text = c_.string(scratch_);
    else {
      reason = std::string("expected a number or a numeric string, found ") + kind_name(kind);
      c_.skip();
      return false;
    }
    return true;
  }

  static bool exact_value(std::string_view text, Rational& q, std::string& reason) {
    std::string why;
    auto exact = parse_rational(text, why);
    if (!exact) {
      reason = quote_text(text, '\'', 60) + " is not an exact rational: " + why;
      return false;
    }
    q = std::move(*exact);
    return true;
  }

  // Reads the next value as read_rational does. On a fault returns false and sets `reason`;
  // the value is consumed either way. `fast` is set when the number was a ShortDecimal.
  bool read_number(Rational& q, ShortDecimal& d, bool& fast, std::string& reason) {
    std::string_view text;
    if (!number_text(text, reason)) return false;
    if ((fast = parse_short_decimal(text, d))) {
      assign_short_decimal(q, d);
      return true;
    }
    return exact_value(text, q, reason);
  }

  // read_number into a probability: a short decimal (every generated file) is held in
  // machine words and never becomes a GMP rational.
  bool read_probability(CompactRational& p, ShortDecimal& d, bool& fast, std::string& reason) {
    std::string_view text;
    if (!number_text(text, reason)) return false;
    if ((fast = parse_short_decimal(text, d))) {
      p = CompactRational::from_short_decimal(d);
      return true;
    }
    Rational q;
    if (!exact_value(text, q, reason)) return false;
    p = q;
    return true;
  }

  void read_mdp(RawMdp& m, const std::string& ptr) {
    m.present = true;
    m.kind = c_.peek();
    if (m.kind != Kind::object) return c_.skip();
    c_.open_object();
    std::string_view key;
    while (c_.next_member(key)) {
      if (key == "gamma") {
        m.has_gamma = true;
        ShortDecimal d;
        bool fast;
        std::string reason;
        if (!read_number(m.gamma, d, fast, reason)) m.gamma_fault = Fault{pointer_append(ptr, "gamma"), reason};
      } else if (key == "reward") {
        m.has_reward = true;
        read_rewards(m, ptr);
      } else if (key == "transition") {
        m.has_transition = true;
        read_transitions(m, ptr);
      } else {
        unknown(m.unknown_key, ptr, key, {"gamma", "reward", "transition"});
      }
    }
  }

  void read_rewards(RawMdp& m, const std::string& ptr) {
    if ((m.reward_kind = c_.peek()) != Kind::array) return c_.skip();
    c_.open_array();
    for (std::size_t s = 0; c_.next_item(); ++s) {
      const Kind kind = m.reward_row_kind.emplace_back(c_.peek());
      std::size_t a = 0;
      if (kind != Kind::array) {
        c_.skip();
      } else {
        c_.open_array();
        for (; c_.next_item(); ++a) {
          ShortDecimal d;
          bool fast;
          std::string reason;
          if (!read_number(m.rewards.emplace_back(), d, fast, reason) && !m.reward_faults.count(s))
            m.reward_faults.emplace(s, PlacedFault{a, Fault{pointer_append(pointer_append(pointer_append(ptr, "reward"), s), a), reason}});
        }
      }
      m.reward_row_size.push_back(a);
    }
  }

  void read_transitions(RawMdp& m, const std::string& ptr) {
    if ((m.transition_kind = c_.peek()) != Kind::array) return c_.skip();
    c_.open_array();
    for (std::size_t s = 0; c_.next_item(); ++s) {
      const Kind kind = m.block_kind.emplace_back(c_.peek());
      std::size_t a = 0;
      if (kind != Kind::array) {
        c_.skip();
      } else {
        c_.open_array();
        for (; c_.next_item(); ++a) read_row(m, ptr, s, a);
      }
      m.block_size.push_back(a);
    }
  }

  static std::string row_pointer(const std::string& ptr, std::size_t s, std::size_t a) {
    return pointer_append(pointer_append(pointer_append(ptr, "transition"), s), a);
  }

  void read_row(RawMdp& m, const std::string& ptr, std::size_t s, std::size_t a) {
    const std::size_t index = m.rows.size();
    std::vector<Transition>& row = m.rows.emplace_back();
    row.reserve(row_hint_);
    RowShape& shape = m.shapes.emplace_back();
    const Kind kind = c_.peek();
    std::optional<PlacedFault> fault;
    // One entry: its value is read straight into the row; the DOM reader checks no entry
    // after a row's first fault, so neither does this one. A sparse entry whose value is at
    // fault stays, for the range check of its key, which the DOM reader makes first.
    auto entry = [&](std::size_t next, std::size_t at, auto&& place) {
      if (fault) return c_.skip();
      Transition& t = row.emplace_back();
      t.next = next;
      ShortDecimal d;
      bool fast;
      std::string reason;
      if (!read_probability(t.probability, d, fast, reason)) {
        fault = PlacedFault{at, Fault{place(), reason}};
      } else if (sign(t.probability) < 0) {
        fault = PlacedFault{at, Fault{place(), "negative probability " + to_rational_string(t.probability.value())}};
      } else {
        sum_.add(t.probability, fast ? &d : nullptr);
        if (kind == Kind::array && sign(t.probability) == 0) row.pop_back();  // a dense zero is no transition
        return;
      }
      if (kind == Kind::array) row.pop_back();
    };
    sum_.reset();
    if (kind == Kind::array) {
      shape.form = RowForm::dense;
      c_.open_array();
      std::size_t j = 0;
      for (; c_.next_item(); ++j) entry(j, j, [&] { return pointer_append(row_pointer(ptr, s, a), j); });
      shape.length = j;
    } else if (kind == Kind::object) {
      // Sparse: zero entries are kept until S is known, for the range check of their keys.
      shape.form = RowForm::sparse;
      c_.open_object();
      std::string_view key;
      for (std::size_t member = 0; c_.next_member(key); ++member) {
        std::size_t next;
        if (fault) {
          c_.skip();
        } else if (!canonical_state_key(key, next)) {
          fault = PlacedFault{member, Fault{pointer_append(row_pointer(ptr, s, a), std::string(key)),
                                            "state key " + quote_text(key) + " is not a state index (a decimal integer)"}};
          c_.skip();
        } else {
          // A canonical key is the decimal text of its index.
          entry(next, member, [&] { return pointer_append(row_pointer(ptr, s, a), std::to_string(next)); });
        }
      }
    } else {
      fault = PlacedFault{0, Fault{row_pointer(ptr, s, a), std::string("a transition row must be an array (dense) or an object "
                                                                       "(sparse), found ") + kind_name(kind)}};
      c_.skip();
    }
    if (fault) m.row_faults.emplace(index, std::move(*fault));
    else shape.sums_to_one = sum_.is_one();
    row_hint_ = row.size();
  }
};

}  // namespace

MdpPair read_mdp_pair(std::string_view text, const ParseOptions& options) {
  RawPair raw = PairParser(text).read();
  return checked_pair(raw, options);
}

}  // namespace ttql
