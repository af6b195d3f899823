#include "mdp_file.hpp"

#include <filesystem>
#include <map>

#include "json_doc.hpp"
#include "limits.hpp"

namespace chk {
namespace {

// An input number as an exact rational; `digits` counts the digits of all of them so far.
mpq_class number(const Node& n, const std::string& ptr, std::size_t& digits) {
  if (n.kind != Node::number && n.kind != Node::string) reject(ptr, "expected a number");
  auto q = parse_number(n.text);
  if (!q) reject(ptr, "not an exact rational");
  if ((digits += mpz_sizeinbase(q->get_num_mpz_t(), 10) + mpz_sizeinbase(q->get_den_mpz_t(), 10)) > input_limits.pair_digits)
    beyond_limit(ptr, "the pair's numbers have at most " + std::to_string(input_limits.pair_digits) +
                          " digits in all (see --max-input-mib)");
  return *q;
}

Mdp read_mdp(const Node& n, const std::string& ptr, std::size_t S, std::size_t A, bool normalize, std::size_t& digits) {
  expect_keys(n, ptr, {"gamma", "reward", "transition"});
  Mdp m{S, A, number(at(n, ptr, "gamma"), child(ptr, "gamma"), digits), {}, {}};
  if (m.gamma < 0 || m.gamma >= 1) reject(child(ptr, "gamma"), "gamma outside [0,1)");
  const auto &rew = array(at(n, ptr, "reward"), child(ptr, "reward"), S),
             &tr = array(at(n, ptr, "transition"), child(ptr, "transition"), S);
  for (std::size_t s = 0; s < S; ++s) {
    const std::string rp = child(child(ptr, "reward"), s), tp = child(child(ptr, "transition"), s);
    const auto &rs = array(rew[s], rp, A), &ts = array(tr[s], tp, A);
    for (std::size_t a = 0; a < A; ++a) {
      m.r.push_back(number(rs[a], child(rp, a), digits));
      const std::string row_ptr = child(tp, a);
      std::map<std::size_t, mpq_class> row;
      if (ts[a].kind == Node::array) {
        const auto& dense = array(ts[a], row_ptr, S);
        for (std::size_t j = 0; j < S; ++j) row[j] = number(dense[j], child(row_ptr, j), digits);
      } else if (ts[a].kind == Node::object) {
        for (const auto& [k, v] : ts[a].members)
          row[index(Node{Node::number, k, {}, {}}, child(row_ptr, k), S)] = number(v, child(row_ptr, k), digits);
      } else {
        reject(row_ptr, "a row must be an array or an object");
      }
      mpq_class sum = 0;
      for (auto& [j, p] : row) {
        if (p < 0) reject(child(row_ptr, j), "negative probability");
        sum += p;
      }
      if (normalize ? sum == 0 : sum != 1) reject(row_ptr, "row does not sum to 1");
      std::vector<std::pair<std::size_t, mpq_class>> out;
      for (auto& [j, p] : row)
        if (p != 0) out.emplace_back(j, mpq_class(p / sum));
      m.P.push_back(std::move(out));
    }
  }
  return m;
}

}  // namespace

PairFile load_pair(const std::string& bytes, const std::string& path, bool normalize) {
  try {
    const Node doc = parse_json(bytes);
    expect_keys(doc, "", {"source", "target"}, {"format", "name"});
    if (const Node* f = find(doc, "format"); f && str(*f, "/format") != "ttql-mdp-pair/1")
      reject("/format", "unsupported format");
    PairFile p;
    p.sha256 = sha256_hex(bytes);
    p.name = find(doc, "name") ? str(*find(doc, "name"), "/name") : std::filesystem::path(path).stem().string();
    const Node& r = at(at(doc, "", "source"), "/source", "reward");
    if (r.kind != Node::array || r.items.empty() || r.items[0].kind != Node::array || r.items[0].items.empty())
      reject("/source/reward", "expected a non-empty array of non-empty arrays");
    const std::size_t S = r.items.size(), A = r.items[0].items.size();
    std::size_t digits = 0;
    p.source = read_mdp(at(doc, "", "source"), "/source", S, A, normalize, digits);
    p.target = read_mdp(at(doc, "", "target"), "/target", S, A, normalize, digits);
    p.same_P = p.source.P == p.target.P, p.same_r = p.source.r == p.target.r,
    p.same_gamma = p.source.gamma == p.target.gamma;
    for (std::size_t i = 0; i < p.source.r.size(); ++i) {
      p.reward_distance = std::max(p.reward_distance, abs_of(p.source.r[i] - p.target.r[i]));
      std::map<std::size_t, mpq_class> diff;
      for (const auto& [s, x] : p.source.P[i]) diff[s] += x;
      for (const auto& [s, x] : p.target.P[i]) diff[s] -= x;
      mpq_class row = 0;
      for (const auto& [s, x] : diff)
        row += abs_of(x), p.entrywise_distance = std::max(p.entrywise_distance, abs_of(x));
      p.induced_distance = std::max(p.induced_distance, row);
    }
    return p;
  } catch (const Failure& e) {  // errors of the checker's input: exit code 2, not a rejection
    malformed("(MDP file)" + e.pointer, e.reason);
  }
}

}  // namespace chk
