#include "mdp_file.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "json_doc.hpp"
#include "limits.hpp"
#include "pair_rows.hpp"

namespace chk {
namespace {

// Counts an input number's digits (numerator and denominator, canonical) against the pair's limit.
void count_digits(std::size_t more, const std::string& ptr, std::size_t& digits) {
  if ((digits += more) > input_limits.pair_digits)
    beyond_limit(ptr, "the pair's numbers have at most " + std::to_string(input_limits.pair_digits) +
                          " digits in all (see --max-input-mib)");
}

// An input number as an exact rational; `digits` counts the digits of all of them so far.
mpq_class number(const Node& n, const std::string& ptr, std::size_t& digits) {
  if (n.kind != Node::number && n.kind != Node::string) reject(ptr, "expected a number");
  auto q = parse_number(n.text);
  if (!q) reject(ptr, "not an exact rational");
  count_digits(mpz_sizeinbase(q->get_num_mpz_t(), 10) + mpz_sizeinbase(q->get_den_mpz_t(), 10), ptr, digits);
  return *q;
}

// Whether the entries sum to exactly 1, in 128-bit integers over their common denominator;
// nullopt if an entry is not inline, or that denominator or a partial sum does not fit.
std::optional<bool> sums_to_one(const Rationals& values, const std::vector<std::pair<std::uint32_t, std::uint64_t>>& entries) {
  std::uint64_t L = 1;
  for (const auto& e : entries) {
    const auto x = values.small(e.second);
    if (!x) return std::nullopt;
    const std::uint64_t step = x->den / std::gcd(L, x->den);
    if (__builtin_mul_overflow(L, step, &L)) return std::nullopt;
  }
  __int128 total = 0;
  for (const auto& e : entries) {
    const auto x = values.small(e.second);  // |num| < 2^63, L / den < 2^64: each term below 2^127
    if (__builtin_add_overflow(total, static_cast<__int128>(x->num) * static_cast<__int128>(L / x->den), &total))
      return std::nullopt;
  }
  return total == static_cast<__int128>(L);
}

// A row's entries (column, index into `values`) in document order: no probability negative
// (the first by column reported), the sum 1 (or, normalizing, not 0); appends the row to m.
void finish_row(const std::string& row_ptr, const Rationals& values, std::vector<std::pair<std::uint32_t, std::uint64_t>>& entries,
                bool normalize, Mdp& m) {
  std::sort(entries.begin(), entries.end());  // columns are distinct
  for (const auto& [j, k] : entries)
    if (values.sign(k) < 0) reject(child(row_ptr, j), "negative probability");
  mpq_class sum = 1, p;
  const auto one = normalize ? std::nullopt : sums_to_one(values, entries);
  if (!one) {
    sum = 0;
    for (const auto& [j, k] : entries) values.get(k, p), sum += p;
  }
  if (one ? !*one : normalize ? sum == 0 : sum != 1) reject(row_ptr, "row does not sum to 1");
  if (sum != 1) ++m.rescaled_rows, m.largest_deviation = std::max(m.largest_deviation, mpq_class(abs(sum - 1)));
  for (const auto& [j, k] : entries) {
    if (values.sign(k) == 0) continue;
    m.col.push_back(j);
    if (sum == 1) {
      m.p.push_copy(values, k);
    } else {
      values.get(k, p);
      m.p.push(p / sum);
    }
  }
  m.row_start.push_back(m.col.size());
}

// The number of entries of state s's reward row: the tree's items or the streamed count (a
// row that is no array counts 0; it is rejected in its turn).
std::size_t reward_count(const StreamedRewards& rewards, std::size_t s) {
  const auto kept = rewards.kept.find(s);
  if (kept != rewards.kept.end()) return kept->second.kind == Node::array ? kept->second.items.size() : 0;
  return rewards.end[s] - (s ? rewards.end[s - 1] : 0);
}

// Copies the last row and reward appended to m (choice k(s) - 1 of the state being read) as
// the next choice: an alias (docs/certificate-spec.md, "Ragged pairs").
void append_alias(Mdp& m) {
  const std::size_t last = m.row_start.size() - 2;
  m.r.push_copy(m.r, m.r.size() - 1);
  for (std::uint64_t e = m.row_start[last]; e < m.row_start[last + 1]; ++e) m.col.push_back(m.col[e]), m.p.push_copy(m.p, e);
  m.row_start.push_back(m.col.size());
}

// source: null for the source, whose reward rows give k(s) (one at least); else the source,
// whose counts the target's rows must repeat.
Mdp read_mdp(const Node& n, const std::string& ptr, std::size_t S, std::size_t A, bool normalize, std::size_t& digits,
             const StreamedRewards& rewards, const StreamedTransitions& rows, const Mdp* source) {
  expect_keys(n, ptr, {"gamma", "reward", "transition"});
  Mdp m{S, A, number(at(n, ptr, "gamma"), child(ptr, "gamma"), digits), {}, {}, {0}, {}, {}, {}, 0, {}};
  if (m.gamma < 0 || m.gamma >= 1) reject(child(ptr, "gamma"), "gamma outside [0,1)");
  const std::string rew_ptr = child(ptr, "reward"), tr_ptr = child(ptr, "transition");
  array(at(n, ptr, "reward"), rew_ptr), expect_size(rew_ptr, rewards.end.size(), S);
  array(at(n, ptr, "transition"), tr_ptr), expect_size(tr_ptr, rows.state_end.size(), S);
  m.row_start.reserve(S * A + 1), m.r.reserve(S * A);
  m.col.reserve(rows.values.size()), m.p.reserve(rows.values.size());
  Rationals kept_values;  // the numbers of a kept row, read by the tree rules
  std::vector<std::pair<std::uint32_t, std::uint64_t>> entries;
  std::vector<std::uint32_t> k(S);
  for (std::size_t s = 0; s < S; ++s) {
    const std::string rp = child(rew_ptr, s), tp = child(tr_ptr, s);
    const auto kept_r = rewards.kept.find(s), kept_t = rows.kept.find(s);
    if (kept_r != rewards.kept.end()) array(kept_r->second, rp);
    const std::size_t K = k[s] = static_cast<std::uint32_t>(reward_count(rewards, s));
    if (!source && K == 0) reject(rp, "a state needs at least one choice (give it a self-loop)");
    if (source && K != source->choices(s))
      reject(rp, "expected " + std::to_string(source->choices(s)) + " rewards, as the source's state " + std::to_string(s) +
                     " has (a pair shares its choice sets)");
    const Node* rs = kept_r == rewards.kept.end() ? nullptr : kept_r->second.items.data();
    const std::uint64_t r0 = s ? rewards.end[s - 1] : 0;
    const Node* ts = kept_t == rows.kept.end() ? nullptr : array(kept_t->second, tp, K).data();
    const std::uint64_t row0 = s ? rows.state_end[s - 1] : 0;
    if (!ts) expect_size(tp, rows.state_end[s] - row0, K);
    for (std::size_t a = 0; a < K; ++a) {
      if (rs) {
        m.r.push(number(rs[a], child(rp, a), digits));
      } else {
        count_digits(rewards.values.digits(r0 + a), child(rp, a), digits);
        m.r.push_copy(rewards.values, r0 + a);
      }
      const std::string row_ptr = child(tp, a);
      entries.clear();
      if (ts) {  // the tree rules
        kept_values.release();
        if (ts[a].kind == Node::array) {
          const auto& dense = array(ts[a], row_ptr, S);
          for (std::size_t j = 0; j < S; ++j)
            kept_values.push(number(dense[j], child(row_ptr, j), digits)), entries.emplace_back(static_cast<std::uint32_t>(j), j);
        } else if (ts[a].kind == Node::object) {
          for (const auto& [key, v] : ts[a].members) {
            const auto j = index(Node{Node::number, key, {}, {}}, child(row_ptr, key), S);
            kept_values.push(number(v, child(row_ptr, key), digits));
            entries.emplace_back(static_cast<std::uint32_t>(j), kept_values.size() - 1);
          }
        } else {
          reject(row_ptr, "a row must be an array or an object");
        }
        finish_row(row_ptr, kept_values, entries, normalize, m);
        continue;
      }
      const std::size_t row = row0 + a;
      const std::uint64_t first = row ? rows.row_end[row - 1] : 0, last = rows.row_end[row];
      if (rows.dense[row]) expect_size(row_ptr, last - first, S);
      for (std::uint64_t e = first; e < last; ++e) {
        const std::string entry_ptr = child(row_ptr, rows.col[e]);  // a key is canonical: its index
        if (rows.col[e] >= S) reject(entry_ptr, "expected an integer in [0, " + std::to_string(S) + ")");
        count_digits(rows.values.digits(e), entry_ptr, digits);
        entries.emplace_back(rows.col[e], e);
      }
      finish_row(row_ptr, rows.values, entries, normalize, m);
    }
    for (std::size_t a = K; a < A; ++a) append_alias(m);
  }
  if (std::any_of(k.begin(), k.end(), [A](std::uint32_t K) { return K != A; })) m.k = std::move(k);
  return m;
}

// The common case of distances(), exactly in 128-bit integers: max(q, n / L) into q.
void raise(mpq_class& q, __int128 n, std::uint64_t L) {
  __int128 a, b;
  if (mpz_fits_slong_p(q.get_num_mpz_t()) && mpz_fits_slong_p(q.get_den_mpz_t()) &&
      !__builtin_mul_overflow(n, mpz_get_si(q.get_den_mpz_t()), &a) &&
      !__builtin_mul_overflow(static_cast<__int128>(mpz_get_si(q.get_num_mpz_t())), L, &b) && a <= b)
    return;
  mpz_class z(static_cast<unsigned long>(n >> 64));  // n >= 0
  mpq_class x((z << 64) + static_cast<unsigned long>(n), L);
  x.canonicalize();
  q = std::max(q, x);
}
// |x - y| over L = lcm of their denominators, inline; false if that does not fit.
bool difference(const Rationals& xs, std::size_t i, const Rationals& ys, std::size_t j, __int128& d, std::uint64_t& L) {
  const auto x = xs.small(i), y = ys.small(j);
  if (!x || !y || __builtin_mul_overflow(x->den / std::gcd(x->den, y->den), y->den, &L)) return false;
  return !__builtin_sub_overflow(static_cast<__int128>(x->num) * (L / x->den), static_cast<__int128>(y->num) * (L / y->den), &d) &&
         (d >= 0 || !__builtin_sub_overflow(static_cast<__int128>(0), d, &d));  // |x - y| L
}
// Row i's sum and largest |P1 - P2| over L, the lcm of both rows' denominators (below 2^64: each
// term is at most L, probabilities being at most 1); false where an entry is not inline.
bool row_distance(const Mdp& x, const Mdp& y, std::size_t i, __int128& sum, __int128& top, std::uint64_t& L) {
  L = 1, sum = 0, top = 0;
  for (const Mdp* m : {&x, &y})
    for (std::uint64_t k = m->row_start[i]; k < m->row_start[i + 1]; ++k)
      if (const auto p = m->p.small(k); !p || (L % p->den && __builtin_mul_overflow(L, p->den / std::gcd(L % p->den, p->den), &L)))
        return false;
  auto at = [&](const Mdp& m, std::uint64_t k) { return static_cast<__int128>(m.p.small(k)->num) * (L / m.p.small(k)->den); };
  for (std::uint64_t k = x.row_start[i], l = y.row_start[i]; k < x.row_start[i + 1] || l < y.row_start[i + 1];) {
    const bool take_x = k < x.row_start[i + 1] && (l == y.row_start[i + 1] || x.col[k] <= y.col[l]);
    const bool take_y = l < y.row_start[i + 1] && (k == x.row_start[i + 1] || y.col[l] <= x.col[k]);
    __int128 d = (take_x ? at(x, k++) : 0) - (take_y ? at(y, l++) : 0);
    d = d < 0 ? -d : d, sum += d, top = std::max(top, d);
  }
  return true;
}

// max_i |r1 - r2|, and over rows the sum and the largest of |P1 - P2|, merging sorted rows.
void distances(PairFile& p) {
  p.source.r_norm = max_abs(p.source.r), p.target.r_norm = max_abs(p.target.r);
  const Mdp &x = p.source, &y = p.target;
  mpq_class a, b, d, row;
  __int128 sum, top;
  std::uint64_t L;
  for (std::size_t i = 0; i < x.r.size(); ++i) {
    if (difference(x.r, i, y.r, i, sum, L)) {
      raise(p.reward_distance, sum, L);
    } else {
      x.r.get(i, a), y.r.get(i, b), d = a - b;
      p.reward_distance = std::max(p.reward_distance, abs_of(d));
    }
    if (row_distance(x, y, i, sum, top, L)) {
      raise(p.induced_distance, sum, L), raise(p.entrywise_distance, top, L);
      continue;
    }
    row = 0;
    std::uint64_t k = x.row_start[i], l = y.row_start[i];
    while (k < x.row_start[i + 1] || l < y.row_start[i + 1]) {
      const bool take_x = k < x.row_start[i + 1] && (l == y.row_start[i + 1] || x.col[k] <= y.col[l]);
      const bool take_y = l < y.row_start[i + 1] && (k == x.row_start[i + 1] || y.col[l] <= x.col[k]);
      a = 0, b = 0;
      if (take_x) x.p.get(k++, a);
      if (take_y) y.p.get(l++, b);
      d = abs_of(a - b), row += d;
      p.entrywise_distance = std::max(p.entrywise_distance, d);
    }
    p.induced_distance = std::max(p.induced_distance, row);
  }
}

}  // namespace

PairFile load_pair(const std::string& bytes, const std::string& path, bool normalize) {
  try {
    PairStreams streams;
    std::string_view text = bytes;  // the producer skips a UTF-8 byte-order mark, and only a whole one
    if (!text.empty() && text[0] == '\xef') {
      if (text.substr(0, 3) != "\xef\xbb\xbf") malformed("", "invalid byte-order mark; must be EF BB BF if given");
      text.remove_prefix(3);
    }
    const Node doc = parse_json(text, streams.sinks());
    expect_keys(doc, "", {"source", "target"}, {"format", "name"});
    if (const Node* f = find(doc, "format"); f && str(*f, "/format") != "ttql-mdp-pair/1")
      reject("/format", "unsupported format");
    PairFile p;
    p.sha256 = sha256_hex(bytes);
    p.name = find(doc, "name") ? str(*find(doc, "name"), "/name") : std::filesystem::path(path).stem().string();
    const Node& r = at(at(doc, "", "source"), "/source", "reward");
    const StreamedRewards& first = streams.reward[0];
    const auto kept0 = first.kept.find(0);
    const bool empty_row0 = first.end.empty() || (kept0 != first.kept.end() ? kept0->second.kind != Node::array ||
                                                                                  kept0->second.items.empty()
                                                                            : first.end[0] == 0);
    if (r.kind != Node::array || empty_row0)
      reject("/source/reward", "expected a non-empty array of non-empty arrays");
    // A: the most choices of a state; shorter states are padded with aliases
    // (docs/certificate-spec.md, "Ragged pairs").
    const std::size_t S = first.end.size();
    std::size_t A = 0;
    for (std::size_t s = 0; s < S; ++s) A = std::max(A, reward_count(first, s));
    std::size_t digits = 0;
    p.source = read_mdp(at(doc, "", "source"), "/source", S, A, normalize, digits, streams.reward[0],
                        streams.transition[0], nullptr);
    streams.reward[0].release(), streams.transition[0].release();
    p.target = read_mdp(at(doc, "", "target"), "/target", S, A, normalize, digits, streams.reward[1],
                        streams.transition[1], &p.source);
    streams.reward[1].release(), streams.transition[1].release();
    p.same_P = p.source.same_transitions(p.target), p.same_r = p.source.r == p.target.r,
    p.same_gamma = p.source.gamma == p.target.gamma;
    distances(p);
    return p;
  } catch (const Failure& e) {  // errors of the checker's input: exit code 2, not a rejection
    malformed("(MDP file)" + e.pointer, e.reason);
  }
}

}  // namespace chk
