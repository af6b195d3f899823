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
  return states == o.states && actions == o.actions && gamma == o.gamma && reward == o.reward && rows == o.rows;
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

Rational read_rational(const JsonValue& v, const std::string& ptr) {
  if (v.kind != JsonValue::Kind::number && v.kind != JsonValue::Kind::string)
    throw InputError(ptr, std::string("expected a number or a numeric string, found ") + kind_name(v.kind));
  std::string why;
  auto q = parse_rational(v.text, why);
  if (!q) throw InputError(ptr, quote_text(v.text, '\'', 60) + " is not an exact rational: " + why);
  return *q;
}

}  // namespace ttql
