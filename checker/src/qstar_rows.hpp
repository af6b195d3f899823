// A qstar certificate's two large arrays, /q (S rows of A enclosures) and /policy (S actions),
// as the reader streams them: compact, with no tree per entry. A row or action that breaks a
// rule seen on its own (a kind, a key, a rational's text, lo > hi) is kept as its tree, and
// verify_qstar checks it in its turn by the unchanged rules: the same message and pointer.
#pragma once
#include <map>

#include "json_doc.hpp"
#include "mdp_file.hpp"
#include "rationals.hpp"

namespace chk {

struct QGrid {  // the enclosures [lo[i], hi[i]], i = s*A + a
  Rationals lo, hi;
  std::size_t size() const { return lo.size(); }
};

// Rules 7-9 on the common case in 128-bit integers (residual128.cpp): the grid over one
// denominator D, a multiple of `D0` and of every endpoint's, lo = L / D and hi = H / D (L + H
// and H - L fit too); nullopt if an endpoint is not inline or a value needs more than 127 bits.
using i128 = __int128;
struct Scaled {
  i128 D = 1;
  std::vector<i128> L, H;
};
std::optional<Scaled> scaled(const QGrid& g, i128 D0 = 1);
std::optional<bool> equal_over(i128 x, i128 D, const mpq_class& w);  // x / D == w; nullopt: undecided
// |T q_hat - q_hat| <= eps at every entry, q_hat the centres; false where 128 bits do not decide.
bool residuals_within(MdpRef m, const Scaled& c, const mpq_class& eps);
// sup_distance (checker.hpp) of two grids, or nullopt where 128 bits do not decide.
std::optional<std::pair<Interval, std::size_t>> sup_distance128(const QGrid& a, const QGrid& b);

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
