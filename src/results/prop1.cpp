#include "ttql/results/prop1.hpp"

#include <algorithm>
#include <cmath>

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

namespace {

// Calls visit(x, y) for each next state of rows ra, rb (sorted by next state) with the two
// probabilities there (a missing entry is null).
template <class Visit>
void merge_rows(const std::vector<Transition>& ra, const std::vector<Transition>& rb, Visit&& visit) {
  std::size_t j = 0, k = 0;
  while (j < ra.size() || k < rb.size()) {
    if (k == rb.size() || (j < ra.size() && ra[j].next < rb[k].next)) visit(&ra[j++].probability, nullptr);
    else if (j == ra.size() || rb[k].next < ra[j].next) visit(nullptr, &rb[k++].probability);
    else visit(&ra[j++].probability, &rb[k++].probability), void();
  }
}

// Row i's sum (induced) or max (entrywise) of |P_a - P_b|, exactly.
Rational row_distance(const std::vector<Transition>& ra, const std::vector<Transition>& rb, PNorm norm) {
  Rational row = 0, d;
  merge_rows(ra, rb, [&](const CompactRational* x, const CompactRational* y) {
    d = abs_q((x ? x->value() : Rational(0)) - (y ? y->value() : Rational(0)));
    if (norm == PNorm::induced) row += d;
    else if (d > row) row = d;
  });
  return row;
}

// The same in doubles. Each probability is rounded once and each difference and addition
// once more, with relative error at most 2u (u = 2^-53, any rounding mode), and each row
// sums to exactly 1 on both sides; so for rows of at most K entries in all, the result is
// within (4K + 9) 2u of the exact value, plus K 2^-1074 per row for underflow.
double row_distance_approx(const std::vector<Transition>& ra, const std::vector<Transition>& rb, PNorm norm) {
  double row = 0;
  merge_rows(ra, rb, [&](const CompactRational* x, const CompactRational* y) {
    const double d = std::abs((x ? to_double_nearest(*x) : 0.0) - (y ? to_double_nearest(*y) : 0.0));
    row = norm == PNorm::induced ? row + d : std::max(row, d);
  });
  return row;
}

}  // namespace

// The exact maximum over rows, computed exactly only for the rows whose double value is
// within the error bound of the largest: a row below that cannot attain the maximum.
Rational transition_distance(const Mdp& a, const Mdp& b, PNorm norm) {
  if (a.rows.shares_with(b.rows)) return 0;
  std::vector<double> approx(a.pairs());
  double largest = 0;
  std::size_t entries = 0;  // K
  for (std::size_t i = 0; i < a.pairs(); ++i) {
    approx[i] = row_distance_approx(a.rows[i], b.rows[i], norm);
    largest = std::max(largest, approx[i]);
    entries = std::max(entries, a.rows[i].size() + b.rows[i].size());
  }
  // margin m >= 20u bounds each row's error; the true maximiser has approx >= largest - 2m, and
  // largest - 3m rounded (error <= 2u * 2 < m) stays below that.
  const double k = static_cast<double>(entries), margin = (4 * k + 10) * 0x1p-52 + k * 0x1p-1074;
  const double threshold = largest - 3 * margin;
  Rational best = 0;
  for (std::size_t i = 0; i < a.pairs(); ++i)
    if (approx[i] >= threshold) best = std::max(best, row_distance(a.rows[i], b.rows[i], norm));
  return best;
}

PairDistances measure_distances(const MdpPair& pair) {
  return PairDistances{reward_distance(pair.source, pair.target),
                       transition_distance(pair.source, pair.target, PNorm::induced),
                       transition_distance(pair.source, pair.target, PNorm::entrywise),
                       reward_sup_norm(pair.source), reward_sup_norm(pair.target)};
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
  b.transition_term = gpp * d.reward_norm(r_p) / ((1 - gpp) * (1 - gpp)) * d.transition(norm);
  b.gamma_term = abs_q(g1 - g2) / ((1 - g1) * (1 - g2)) * d.reward_norm(r_pp);
  b.total = b.reward_term + b.transition_term + b.gamma_term;
  return b;
}

Rational step_bound(const MdpPair& pair, const PairDistances& d, Corner from, Component changed, PNorm norm) {
  const Rational g = side(pair, from.gamma).gamma;
  switch (changed) {
    case Component::r: return d.reward / (1 - g);
    case Component::P:
      return g * d.reward_norm(from.r) / ((1 - g) * (1 - g)) * d.transition(norm);
    case Component::gamma: {
      const Rational g1 = pair.source.gamma, g2 = pair.target.gamma;
      return abs_q(g1 - g2) / ((1 - g1) * (1 - g2)) * d.reward_norm(from.r);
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
