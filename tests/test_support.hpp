// Test helpers: hand-built MDPs, seeded random rational MDPs, and a deliberately naive
// exact Bellman operator used as an oracle independent of src/exact_solver.cpp.
#pragma once
#include "ttql/core/rational.hpp"

#include <random>
#include <string>
#include <vector>

#include "ttql/mdp/mdp.hpp"

namespace ttql::test {

// "p/q" or an integer, base 10, in lowest terms (Boost keeps "P/Q" text as written).
inline Rational Q(const std::string& text) {
  Rational q(text);
  ttql::canonicalize(q);
  return q;
}

// rows[s*A+a] lists (next, probability) pairs; probabilities must sum to 1.
inline Mdp make_mdp(std::size_t S, std::size_t A, Rational gamma, std::vector<Rational> reward,
                    std::vector<std::vector<std::pair<std::size_t, Rational>>> rows) {
  Mdp m;
  m.states = S;
  m.actions = A;
  m.gamma = gamma;
  m.reward = std::move(reward);
  for (auto& r : rows) {
    std::vector<Transition> row;
    for (auto& [s, p] : r) row.push_back(Transition{s, p});
    m.rows.push_back(std::move(row));
  }
  return m;
}

// Random MDP with small-denominator rational data, rows with 1..S successors.
inline Mdp random_mdp(std::mt19937_64& rng, std::size_t S, std::size_t A, bool negative_rewards = false) {
  auto uni = [&](long lo, long hi) { return lo + static_cast<long>(rng() % static_cast<unsigned long>(hi - lo + 1)); };
  Mdp m;
  m.states = S;
  m.actions = A;
  m.gamma = Rational(uni(0, 19), 20);
  canonicalize(m.gamma);
  for (std::size_t i = 0; i < S * A; ++i) {
    Rational r(uni(negative_rewards ? -30 : 0, 30), uni(1, 7));
    canonicalize(r);
    m.reward.push_back(r);
    std::vector<long> w(S, 0);
    long total = 0;
    for (std::size_t s = 0; s < S; ++s)
      if (rng() % 2 || s == i % S) total += (w[s] = uni(1, 9));
    std::vector<Transition> row;
    for (std::size_t s = 0; s < S; ++s)
      if (w[s]) {
        Rational p(w[s], total);
        canonicalize(p);
        row.push_back(Transition{s, p});
      }
    m.rows.push_back(row);
  }
  return m;
}

// (T q)(s,a) by the textbook formula, in plain mpq arithmetic.
inline std::vector<Rational> naive_bellman(const Mdp& m, const std::vector<Rational>& q) {
  std::vector<Rational> v(m.states);
  for (std::size_t s = 0; s < m.states; ++s) {
    v[s] = q[s * m.actions];
    for (std::size_t a = 1; a < m.actions; ++a) v[s] = std::max(v[s], q[s * m.actions + a]);
  }
  std::vector<Rational> out(m.pairs());
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    Rational e = 0;
    for (const auto& t : m.rows[i]) e += t.probability.value() * v[t.next];
    out[i] = m.reward[i] + m.gamma * e;
  }
  return out;
}

// examples/hand-pair.json, built by hand (its source's Q* is 2, 2/3; 2/3, 4/3).
inline MdpPair hand_pair() {
  MdpPair p;
  p.name = "hand-pair";
  p.source = make_mdp(2, 2, Q("1/2"), {1, 0, 0, Q("1/2")}, {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("1/2")}, {1, Q("1/2")}}});
  p.target = make_mdp(2, 2, Q("3/5"), {Q("9/10"), 0, 0, Q("1/2")},
                      {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("3/5")}, {1, Q("2/5")}}});
  return p;
}

}  // namespace ttql::test
