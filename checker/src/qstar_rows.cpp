#include "qstar_rows.hpp"

namespace chk {

void StreamedQ::take(std::size_t s, Node&& row) {
  const std::size_t before = grid.size();
  try {  // interval() is the rule verify_qstar applies to each entry
    for (const Node& e : array(row, "")) {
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
