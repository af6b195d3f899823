// A pair file's reward and transition arrays as the reader streams them, one state at a time,
// straight into compact storage (no tree of the pair). A state whose rows break a rule that
// can be seen without the rest of the file (a kind, a number's text, a sparse key) is kept as
// its tree instead; load_pair checks it later by the unchanged rules, in document order, so
// every message and pointer is the one the tree reader gave.
#pragma once
#include <map>

#include "json_doc.hpp"
#include "rationals.hpp"

namespace chk {

struct StreamedRewards {  // /source/reward or /target/reward
  Rationals values;
  std::vector<std::uint64_t> end;    // state s's values: end[s-1] .. end[s] - 1
  std::map<std::size_t, Node> kept;  // states that are not an array of numbers
  void take(std::size_t s, Node&& row);
  void release() { *this = StreamedRewards(); }
};

struct StreamedTransitions {  // /source/transition or /target/transition
  Rationals values;
  std::vector<std::uint32_t> col;         // per value: its dense index or sparse key
  std::vector<std::uint64_t> row_end;     // per row, like StreamedRewards::end
  std::vector<bool> dense;                // per row: an array (else an object)
  std::vector<std::uint64_t> state_end;   // per state: the end of its rows
  std::map<std::size_t, Node> kept;       // states that are not an array of plain rows
  void take(std::size_t s, Node&& block);
  void release() { *this = StreamedTransitions(); }
};

struct PairStreams {  // [0] source, [1] target
  StreamedRewards reward[2];
  StreamedTransitions transition[2];
  Streams sinks();
};

}  // namespace chk
