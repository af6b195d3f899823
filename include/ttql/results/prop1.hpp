// Proposition 1 of the paper: its right-hand side, the auxiliary MDPs of its proof, and
// the one-component bounds the proof cites. All quantities here are exact rationals.
#pragma once
#include "ttql/core/rational.hpp"

#include <array>
#include <string>
#include <vector>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

// The two readings of ||P1 - P2||_inf in the paper.
enum class PNorm {
  induced,   // max_{s,a} sum_{s'} |P1 - P2|: the operator norm on the sup norm
  entrywise  // max_{s,a,s'} |P1 - P2|
};
const char* pnorm_name(PNorm n);

Rational reward_distance(const Mdp& a, const Mdp& b);  // ||r_a - r_b||_inf
Rational transition_distance(const Mdp& a, const Mdp& b, PNorm norm);

// Which MDP of the pair a component is taken from.
enum class Side { source = 0, target = 1 };
const char* side_name(Side s);

// The pair's component distances and reward norms, computed once (each is a pass over the
// whole model) and shared by every bound below.
struct PairDistances {
  Rational reward, transition_induced, transition_entrywise;
  Rational source_reward_norm, target_reward_norm;  // ||r||_inf of each MDP
  const Rational& transition(PNorm n) const { return n == PNorm::induced ? transition_induced : transition_entrywise; }
  const Rational& reward_norm(Side s) const { return s == Side::source ? source_reward_norm : target_reward_norm; }
};
PairDistances measure_distances(const MdpPair& pair);

// A corner of the cube of auxiliary MDPs (P_i, r_j, gamma_k), i, j, k in {source, target}.
struct Corner {
  Side p, r, gamma;
  std::string label() const;  // e.g. "P1,r2,g1" (1 = source, 2 = target, as in the paper)
  bool operator==(const Corner&) const = default;
};
Mdp make_corner(const MdpPair& pair, Corner c);

// Proposition 1's right-hand side for one (gamma', gamma'', r', r'') in Omega.
struct Prop1Bound {
  Rational reward_term, transition_term, gamma_term, total;
};
Prop1Bound prop1_rhs(const MdpPair& pair, const PairDistances& d, Side gamma_p, Side gamma_pp, Side r_p, Side r_pp, PNorm norm);

enum class Component { r, P, gamma };
const char* component_name(Component c);

// The bound the proof cites for two MDPs that differ in `changed` only, evaluated at
// corner `from` (which holds the other two components):
//   r:     ||r1 - r2|| / (1 - gamma)
//   P:     gamma ||r|| / (1 - gamma)^2 * ||P1 - P2||   (norm as given)
//   gamma: |gamma1 - gamma2| / ((1 - gamma1)(1 - gamma2)) * ||r||
Rational step_bound(const MdpPair& pair, const PairDistances& d, Corner from, Component changed, PNorm norm);

// Flips one component of a corner from source to target.
Corner flip(Corner c, Component changed);

// The 6 orders in which the proof can change r, P and gamma.
std::vector<std::array<Component, 3>> all_orders();
std::string order_name(const std::array<Component, 3>& order);  // e.g. "r,P,gamma"

}  // namespace ttql
