#include "qstar_rows.hpp"

#include <numeric>

namespace chk {
namespace {

// rational()'s text rule, on its common case: "P" or "P/Q" in canonical decimal with P, Q
// below 2^63 (no sign but '-', no leading zero, no "-0", Q > 1, lowest terms). nullopt for
// anything else, which rational() itself then decides.
std::optional<SmallRational> canonical_small(const Node& n) {
  if (n.kind != Node::string) return std::nullopt;
  const std::string& t = n.text;
  std::size_t i = !t.empty() && t[0] == '-';
  auto part = [&](std::uint64_t& v) {  // 1 to 18 digits, no leading zero but "0" itself
    const std::size_t start = i;
    for (v = 0; i < t.size() && t[i] >= '0' && t[i] <= '9' && i - start < 18; ++i) v = v * 10 + (t[i] - '0');
    return i > start && (t[start] != '0' || i == start + 1);
  };
  std::uint64_t num = 0, den = 1;
  if (!part(num) || (num == 0 && t[0] == '-')) return std::nullopt;
  // gcd(num, den) = 1: den's power of two first, then its odd part (the producer's are small)
  const auto coprime = [&] { const int z = __builtin_ctzll(den); return (!z || num % 2) && std::gcd(den >> z, num % (den >> z)) == 1; };
  if (i < t.size() && t[i] == '/' && (++i, !part(den) || den < 2 || !coprime())) return std::nullopt;
  if (i != t.size()) return std::nullopt;
  return SmallRational{t[0] == '-' ? -static_cast<std::int64_t>(num) : static_cast<std::int64_t>(num), den};
}

// interval()'s rule on an entry both of whose endpoints are canonical_small; false if not that case.
bool small_interval(const Node& e, SmallRational& lo, SmallRational& hi) {
  if (e.kind != Node::object || e.members.size() != 2) return false;
  const Node* l = find(e, "lo");
  const Node* h = find(e, "hi");
  const auto a = l ? canonical_small(*l) : std::nullopt, b = h ? canonical_small(*h) : std::nullopt;
  if (!a || !b) return false;
  lo = *a, hi = *b;
  // lo <= hi, by cross-multiplication (denominators positive; products below 2^127)
  return static_cast<__int128>(lo.num) * hi.den <= static_cast<__int128>(hi.num) * lo.den;
}

}  // namespace

void StreamedQ::take(std::size_t s, Node&& row) {
  const std::size_t before = grid.size();
  try {  // interval() is the rule verify_qstar applies to each entry
    SmallRational lo, hi;
    for (const Node& e : array(row, "")) {
      if (small_interval(e, lo, hi)) {
        grid.lo.push_small(lo), grid.hi.push_small(hi);
        continue;
      }
      const Interval i = interval(e, "");
      grid.lo.push(i.lo), grid.hi.push(i.hi);
    }
  } catch (const Failure&) {
    grid.lo.truncate(before), grid.hi.truncate(before);
    kept.emplace(s, std::move(row));
  }
  end.push_back(grid.size());
}

void StreamedPolicy::take(std::size_t s, Node&& entry) {
  try {
    action.push_back(static_cast<std::uint32_t>(index(entry, "", std::uint64_t{1} << 32)));
  } catch (const Failure&) {
    action.push_back(0);
    kept.emplace(s, std::move(entry));
  }
}

Streams QStarStreams::sinks() {
  return {{"/q", [this](std::size_t s, Node&& n) { q.take(s, std::move(n)); }},
          {"/policy", [this](std::size_t s, Node&& n) { policy.take(s, std::move(n)); }}};
}

}  // namespace chk
