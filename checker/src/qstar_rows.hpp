// A qstar certificate's two large arrays, /q (S rows of A enclosures) and /policy (S actions),
// as the reader streams them: compact, with no tree per entry. A row or action that breaks a
// rule seen on its own (a kind, a key, a rational's text, lo > hi) is kept as its tree, and
// verify_qstar checks it in its turn by the unchanged rules: the same message and pointer.
#pragma once
#include <map>

#include "json_doc.hpp"
#include "rationals.hpp"

namespace chk {

struct QGrid {  // the enclosures [lo[i], hi[i]], i = s*A + a
  Rationals lo, hi;
  std::size_t size() const { return lo.size(); }
};

struct StreamedQ {
  QGrid grid;                        // the entries of the rows not kept
  std::vector<std::uint64_t> end;    // row s's entries: end[s-1] .. end[s] - 1
  std::map<std::size_t, Node> kept;  // rows not an array of valid intervals
  void take(std::size_t s, Node&& row);
};

struct StreamedPolicy {
  std::vector<std::uint32_t> action;  // 0 where kept
  std::map<std::size_t, Node> kept;   // entries not a canonical integer below 2^32
  void take(std::size_t s, Node&& entry);
};

struct QStarStreams {
  StreamedQ q;
  StreamedPolicy policy;
  Streams sinks();  // for parse_json: /q and /policy
};

}  // namespace chk
