// A decided instance as results/ computes it: the statement's two sides, the verdict and
// where each side came from, as plain values. Its certificate document (statement text,
// params, details, file name) is built in documents/ (documents/pair_certificates.hpp) and
// nowhere else.
#pragma once
#include "ttql/core/rational.hpp"

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ttql/core/interval.hpp"
#include "ttql/results/prop1.hpp"
#include "ttql/solve/qstar.hpp"

namespace ttql {

// The reference value iteration compared with a certified Q* (it agreed, or the run stopped).
struct ReferenceCheck {
  std::string method;
  unsigned precision_bits = 0;
  int iterations = 0;
  Rational radius;
  bool width_reached = false;
};

// One distinct MDP of the cube, as the documents that rest on its Q* name it.
struct CubeMdpRef {
  bool source = false, target = false;  // the pair's own source / target MDP (both: they are equal)
  Corner first;                         // its first corner in kCorners order
};

// qstar: the certified residual bound of one distinct MDP of the cube.
struct QStarOf {
  std::string role;              // "source", "target" or "auxiliary"
  std::vector<Corner> corners;   // every corner whose MDP this is, in kCorners order
  std::size_t states = 0, actions = 0;
  Rational gamma;
  std::shared_ptr<const QStarCertificate> cert;  // shared: the instance may outlive the cube
  std::optional<ReferenceCheck> reference;
};

// A (state, action) where a supremum over the Q-table is attained.
struct TableIndex {
  std::size_t state = 0, action = 0;
};

// delta: ||Q1* - Q2*||_inf from the source's and target's qstar certificates.
struct DeltaOf {
  bool same_mdp = false;  // source = target: one qstar certificate serves both
  TableIndex argmax;
};

// prop1: one (gamma', gamma'', r', r'') of Omega and one reading of ||P1 - P2||.
struct Prop1Of {
  Side gamma_p, gamma_pp, r_p, r_pp;
  PNorm norm;
  Rational reward_distance, transition_distance;
  Prop1Bound bound;
};

// prop1.chain: the three one-component bounds along one order.
struct ChainStep {
  Component component;
  Corner from, to;
  Rational bound;
};
struct ChainOf {
  std::array<Component, 3> order;
  PNorm norm;
  std::vector<ChainStep> steps;
};

// prop1.step: one edge of the cube against the bound the proof cites for it.
struct StepOf {
  Component component;
  Corner from, to;
  std::optional<PNorm> norm;  // the P step only
  CubeMdpRef from_mdp, to_mdp;
  bool same_mdp = false;
  TableIndex argmax;
  std::vector<std::array<Component, 3>> orders;  // the chain orders that take this step
};

struct Instance {
  std::string theorem;  // id from docs/design.md: qstar, delta, prop1, prop1.chain, prop1.step
  RatInterval lhs, rhs;
  Verdict verdict = Verdict::undecided;
  std::variant<QStarOf, DeltaOf, Prop1Of, ChainOf, StepOf> of;
};

}  // namespace ttql
