// The auxiliary-MDP cube, and rules 6-8: a qstar certificate's MDP, policy and witness.
#include <algorithm>

#include "checker.hpp"

namespace chk {

std::string label(Corner c) {
  return "P" + std::to_string(c.p + 1) + ",r" + std::to_string(c.r + 1) + ",g" + std::to_string(c.g + 1);
}
const std::array<Corner, 8>& all_corners() {
  static const std::array<Corner, 8> c = {
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}}};
  return c;
}
const std::array<const char*, 6>& all_orders() {
  static const std::array<const char*, 6> o = {"r,P,gamma", "r,gamma,P", "P,r,gamma",
                                               "P,gamma,r", "gamma,r,P", "gamma,P,r"};
  return o;
}
Corner flipped(Corner c, const std::string& component) {
  (component == "r" ? c.r : component == "P" ? c.p : c.g) = 1;
  return c;
}
Mdp corner_mdp(const PairFile& pair, Corner c) {
  const Mdp* side[2] = {&pair.source, &pair.target};
  Mdp m = *side[c.p];
  m.r = side[c.r]->r, m.gamma = side[c.g]->gamma;
  return m;
}
bool same_mdp(const PairFile& pair, Corner a, Corner b) {
  return (a.p == b.p || pair.same_P) && (a.r == b.r || pair.same_r) && (a.g == b.g || pair.same_gamma);
}

Interval check_sides_and_verdict(const Node& doc) {
  const Interval lhs = interval(at(doc, "", "lhs"), "/lhs"), rhs = interval(at(doc, "", "rhs"), "/rhs");
  if (str_at(doc, "", "theorem") != "delta")
    expect_verdict(doc, "", lhs, rhs);
  else if (!(rhs == lhs) || str_at(doc, "", "verdict") != "holds")
    reject("/verdict", "a delta certificate has rhs = lhs and holds");
  return lhs;
}

QStar verify_qstar(const Node& doc, const PairFile& pair) {
  const Node &params = at(doc, "", "params"), &src = at(doc, "", "mdp");
  expect_keys(params, "/params", {"mdp", "corner"});
  expect_keys(src, "/mdp", {"P", "r", "gamma"});
  auto side = [&](const char* k) {
    const std::string& v = str_at(src, "/mdp", k);
    if (v != "source" && v != "target") reject(child("/mdp", k), "expected source or target");
    return v == "target" ? 1 : 0;
  };
  const Corner corner{side("P"), side("r"), side("gamma")};
  const Mdp m = corner_mdp(pair, corner);
  QStar out;
  for (Corner c : all_corners())
    if (same_mdp(pair, c, corner)) out.same.push_back(c);
  const auto& listed = array(at(doc, "", "same_mdp_as"), "/same_mdp_as", out.same.size());
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (str(listed[i], child("/same_mdp_as", i)) != label(out.same[i]))
      reject(child("/same_mdp_as", i), "expected " + label(out.same[i]));
  if (!(out.same[0] == corner)) reject("/mdp", "not the first corner of its MDP (" + label(out.same[0]) + ")");
  if (str_at(params, "/params", "corner") != label(corner)) reject("/params/corner", "does not match /mdp");
  const std::string& role = str_at(params, "/params", "mdp");
  const bool is_source = std::count(out.same.begin(), out.same.end(), Corner{0, 0, 0}),
             is_target = std::count(out.same.begin(), out.same.end(), Corner{1, 1, 1});
  if (!((role == "source" && is_source) || (role == "target" && is_target) ||
        (role == "auxiliary" && !is_source && !is_target)))
    reject("/params/mdp", "role '" + role + "' does not fit the MDP " + label(corner));
  if (index(at(doc, "", "states"), "/states", m.S + 1) != m.S) reject("/states", "wrong state count");
  if (index(at(doc, "", "actions"), "/actions", m.A + 1) != m.A) reject("/actions", "wrong action count");
  if (rational(at(doc, "", "gamma"), "/gamma") != m.gamma) reject("/gamma", "not this MDP's gamma");
  if (const std::string& method = str_at(doc, "", "method"); method != "exact" && method != "enclose")
    reject("/method", "expected exact or enclose");

  auto entry = [&](std::size_t i) { return child(child("/q", i / m.A), i % m.A); };
  const auto& rows = array(at(doc, "", "q"), "/q", m.S);
  std::vector<mpq_class> q_hat;  // the centres
  for (std::size_t s = 0; s < m.S; ++s)
    for (const Node& e : array(rows[s], child("/q", s), m.A)) {
      out.q.push_back(interval(e, entry(out.q.size())));
      q_hat.push_back((out.q.back().lo + out.q.back().hi) / 2);
    }
  const auto& policy = array(at(doc, "", "policy"), "/policy", m.S);
  for (std::size_t s = 0; s < m.S; ++s) {
    std::size_t best = 0;
    for (std::size_t a = 1; a < m.A; ++a) best = q_hat[s * m.A + a] > q_hat[s * m.A + best] ? a : best;
    if (index(policy[s], child("/policy", s), m.A) != best)
      reject(child("/policy", s), "not the smallest greedy action");
  }

  // the witness and the claim ||T q_hat - q_hat|| <= eps
  const Node& w = at(doc, "", "witness");
  const std::string& kind = str_at(w, "/witness", "kind");
  mpq_class eps = 0;
  if (kind == "exact") {
    expect_keys(w, "/witness", {"kind"});
    for (std::size_t i = 0; i < q_hat.size(); ++i)
      if (out.q[i].lo != out.q[i].hi) reject(entry(i), "an exact witness has lo = hi");
  } else if (kind == "residual") {
    expect_keys(w, "/witness", {"kind", "residual_bound", "radius"});
    eps = rational(at(w, "/witness", "residual_bound"), "/witness/residual_bound");
    if (eps < 0 || rational(at(w, "/witness", "radius"), "/witness/radius") != eps / (1 - m.gamma))
      reject("/witness/radius", "radius must be residual_bound / (1 - gamma)");
    for (std::size_t i = 0; i < q_hat.size(); ++i)
      if (out.q[i].hi - out.q[i].lo != 2 * eps / (1 - m.gamma)) reject(entry(i), "width is not 2 * radius");
  } else {
    reject("/witness/kind", "expected exact or residual");
  }
  if (!(interval(at(doc, "", "lhs"), "/lhs") == Interval{0, eps})) reject("/lhs", "must be [0, residual_bound]");
  if (!(interval(at(doc, "", "rhs"), "/rhs") == Interval{eps, eps}))
    reject("/rhs", "must be [residual_bound, residual_bound]");
  bellman_residuals(m, q_hat, "/q", [&](std::size_t i, const mpz_class& num, const mpz_class& den) {
    if (kind == "exact" && num != 0) reject(entry(i), "the Bellman backup differs from this value: T q != q");
    if (abs(num) * eps.get_den() > eps.get_num() * den)
      reject("/witness/residual_bound", "the exact residual at " + entry(i) + " is above the bound");
  });
  if (const Node* ref = find(doc, "reference")) {  // informational, but well-formed
    expect_keys(*ref, "/reference", {"method", "precision_bits", "iterations", "radius", "width_reached", "agrees"});
    if (!boolean(at(*ref, "/reference", "agrees"), "/reference/agrees")) reject("/reference/agrees", "must be true");
  }
  return out;
}

}  // namespace chk
