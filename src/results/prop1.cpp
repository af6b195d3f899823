#include "ttql/results/prop1.hpp"

#include <algorithm>

#include "ttql/core/rational.hpp"

namespace ttql {

const char* pnorm_name(PNorm n) { return n == PNorm::induced ? "induced" : "entrywise"; }
const char* side_name(Side s) { return s == Side::source ? "source" : "target"; }
const char* component_name(Component c) {
  switch (c) {
    case Component::r: return "r";
    case Component::P: return "P";
    case Component::gamma: return "gamma";
  }
  return "?";
}

Rational reward_distance(const Mdp& a, const Mdp& b) {
  Rational best = 0;
  for (std::size_t i = 0; i < a.pairs(); ++i) best = std::max(best, abs_q(a.reward[i] - b.reward[i]));
  return best;
}

Rational transition_distance(const Mdp& a, const Mdp& b, PNorm norm) {
  Rational best = 0, row, d;
  auto accumulate = [&](const Rational& x) {
    d = abs_q(x);
    if (norm == PNorm::induced) row += d;
    else if (d > row) row = d;
  };
  for (std::size_t i = 0; i < a.pairs(); ++i) {
    // Rows are sorted by next state: merge them.
    const auto &ra = a.rows[i], &rb = b.rows[i];
    std::size_t j = 0, k = 0;
    row = 0;
    while (j < ra.size() || k < rb.size()) {
      if (k == rb.size() || (j < ra.size() && ra[j].next < rb[k].next)) accumulate(ra[j++].probability.value());
      else if (j == ra.size() || rb[k].next < ra[j].next) accumulate(rb[k++].probability.value());
      else accumulate(ra[j++].probability.value() - rb[k++].probability.value());
    }
    if (row > best) best = row;
  }
  return best;
}

PairDistances measure_distances(const MdpPair& pair) {
  return PairDistances{reward_distance(pair.source, pair.target),
                       transition_distance(pair.source, pair.target, PNorm::induced),
                       transition_distance(pair.source, pair.target, PNorm::entrywise)};
}

namespace {
const Mdp& side(const MdpPair& pair, Side s) { return s == Side::source ? pair.source : pair.target; }
char digit(Side s) { return s == Side::source ? '1' : '2'; }
}  // namespace

std::string Corner::label() const {
  return std::string("P") + digit(p) + ",r" + digit(r) + ",g" + digit(gamma);
}

Mdp make_corner(const MdpPair& pair, Corner c) {
  Mdp m = side(pair, c.p);  // transitions
  m.reward = side(pair, c.r).reward;
  m.gamma = side(pair, c.gamma).gamma;
  return m;
}

Prop1Bound prop1_rhs(const MdpPair& pair, const PairDistances& d, Side gamma_p, Side gamma_pp, Side r_p, Side r_pp, PNorm norm) {
  const Rational g1 = pair.source.gamma, g2 = pair.target.gamma;
  const Rational gp = side(pair, gamma_p).gamma, gpp = side(pair, gamma_pp).gamma;
  Prop1Bound b;
  b.reward_term = d.reward / (1 - gp);
  b.transition_term = gpp * reward_sup_norm(side(pair, r_p)) / ((1 - gpp) * (1 - gpp)) * d.transition(norm);
  b.gamma_term = abs_q(g1 - g2) / ((1 - g1) * (1 - g2)) * reward_sup_norm(side(pair, r_pp));
  b.total = b.reward_term + b.transition_term + b.gamma_term;
  return b;
}

Rational step_bound(const MdpPair& pair, const PairDistances& d, Corner from, Component changed, PNorm norm) {
  const Rational g = side(pair, from.gamma).gamma;
  switch (changed) {
    case Component::r: return d.reward / (1 - g);
    case Component::P:
      return g * reward_sup_norm(side(pair, from.r)) / ((1 - g) * (1 - g)) * d.transition(norm);
    case Component::gamma: {
      const Rational g1 = pair.source.gamma, g2 = pair.target.gamma;
      return abs_q(g1 - g2) / ((1 - g1) * (1 - g2)) * reward_sup_norm(side(pair, from.r));
    }
  }
  return 0;
}

Corner flip(Corner c, Component changed) {
  switch (changed) {
    case Component::r: c.r = Side::target; break;
    case Component::P: c.p = Side::target; break;
    case Component::gamma: c.gamma = Side::target; break;
  }
  return c;
}

std::vector<std::array<Component, 3>> all_orders() {
  std::array<Component, 3> o{Component::r, Component::P, Component::gamma};
  std::vector<std::array<Component, 3>> out;
  // std::next_permutation needs an ordering; enumerate by index permutations instead.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) out.push_back({o[p[0]], o[p[1]], o[p[2]]});
  return out;
}

std::string order_name(const std::array<Component, 3>& order) {
  return std::string(component_name(order[0])) + "," + component_name(order[1]) + "," + component_name(order[2]);
}

}  // namespace ttql
