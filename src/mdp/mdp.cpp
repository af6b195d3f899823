#include <algorithm>
#include <cctype>
#include <map>

#include "ttql/mdp/mdp.hpp"
#include "ttql/core/names.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {

std::size_t Mdp::nonzeros() const {
  std::size_t n = 0;
  for (const auto& row : rows) n += row.size();
  return n;
}

bool Mdp::operator==(const Mdp& o) const {
  return states == o.states && actions == o.actions && gamma == o.gamma && choice_counts == o.choice_counts &&
         reward == o.reward && rows == o.rows;
}

std::size_t Mdp::real_pairs() const {
  if (choice_counts.empty()) return pairs();
  std::size_t n = 0;
  for (std::uint32_t k : choice_counts) n += k;
  return n;
}

void set_choices(Mdp& m, std::vector<Rational> reward, std::vector<std::vector<Transition>> rows, std::vector<std::uint32_t> counts) {
  const std::size_t A = m.actions;
  if (std::all_of(counts.begin(), counts.end(), [A](std::uint32_t k) { return k == A; })) {
    m.reward = std::move(reward);
    m.rows = std::move(rows);
    m.choice_counts = SharedVector<std::uint32_t>();
    return;
  }
  // Choice a >= k(s) is an exact copy of choice k(s) - 1 (docs/input-format.md).
  std::vector<Rational> padded_reward;
  std::vector<std::vector<Transition>> padded_rows;
  padded_reward.reserve(m.states * A);
  padded_rows.reserve(m.states * A);
  for (std::size_t s = 0, first = 0; s < m.states; first += counts[s++])
    for (std::size_t a = 0; a < A; ++a) {
      const std::size_t i = first + std::min<std::size_t>(a, counts[s] - 1);
      padded_reward.push_back(reward[i]);
      padded_rows.push_back(a < counts[s] ? std::move(rows[i]) : padded_rows.back());
    }
  m.reward = std::move(padded_reward);
  m.rows = std::move(padded_rows);
  m.choice_counts = std::move(counts);
}

void share_equal_components(MdpPair& pair) {
  if (pair.target.rows == pair.source.rows) pair.target.rows = pair.source.rows;
  if (pair.target.reward == pair.source.reward) pair.target.reward = pair.source.reward;
}

Rational reward_sup_norm(const Mdp& m) {
  // The largest and the smallest reward, compared in place: abs_q and copies allocate, and
  // this runs once per Q* certificate over all S*A rewards.
  if (m.reward.empty()) return 0;
  const Rational *highest = &m.reward[0], *lowest = highest;
  for (const Rational& r : m.reward) {
    if (r > *highest) highest = &r;
    else if (r < *lowest) lowest = &r;
  }
  return std::max(abs_q(*highest), abs_q(*lowest));
}

bool rewards_in_unit_interval(const Mdp& m) {
  return std::all_of(m.reward.begin(), m.reward.end(), [](const Rational& r) { return r >= 0 && r <= 1; });
}

void check_normalizable(const Rational& sum, const Rational& tolerance, const std::string& ptr, NormalizationRecord& record) {
  if (sum == 0) throw InputError(ptr, "row has no positive probability, so it cannot be normalized");
  if (sum == 1) return;
  const Rational deviation = abs_q(sum - 1);
  if (deviation > tolerance)
    throw InputError(ptr, "probabilities sum to " + rational_excerpt(sum) + ", further from 1 than --normalize rescales (|sum - 1| > " +
                              rational_excerpt(tolerance) + ", --normalize-tolerance): a row this far off is not rounding; fix the file");
  ++record.rows_rescaled;
  if (deviation > record.largest_deviation) record.largest_deviation = deviation;
}

std::string no_choice_reason(std::size_t s) {
  return "state " + std::to_string(s) + " has no choices (an empty reward row); every state needs at least one: give a state " +
         "without choices a self-loop, reward [0] and transition [{\"" + std::to_string(s) + "\": 1}], as PRISM does for deadlocks";
}

std::string choice_mismatch_reason(std::size_t s, std::size_t target, std::size_t source) {
  return "state " + std::to_string(s) + " has " + std::to_string(target) + " choice(s) in the target but " + std::to_string(source) +
         " in the source; a pair shares its choice sets (choice a of a state is one action in both MDPs)";
}

Rational read_rational(const JsonValue& v, const std::string& ptr) {
  if (v.kind != JsonValue::Kind::number && v.kind != JsonValue::Kind::string)
    throw InputError(ptr, std::string("expected a number or a numeric string, found ") + kind_name(v.kind));
  std::string why;
  auto q = parse_rational(v.text, why);
  if (!q) throw InputError(ptr, quote_text(v.text, '\'', 60) + " is not an exact rational: " + why);
  return *q;
}

}  // namespace ttql
