// Seeded random MDPs in the paper's experimental setting (|S| = |A| = 50, rewards in
// [0, 1]) and sources that differ from them by a chosen distance (docs/experiments.md,
// "The generator"). Same arguments, same MDPs, bit for bit, on every machine: only the
// mt19937_64 engine is used, never the standard library's distributions.
#pragma once
#include "ttql/core/rational.hpp"

#include <cstdint>
#include <ostream>
#include <string>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

struct RandomPairSpec {
  std::uint64_t seed = 1;
  std::size_t states = 50, actions = 50;
  Rational gamma{9, 10};       // the target's discount factor
  std::string differ = "gamma";  // gamma | r | P | all
  Rational distance{1, 20};    // d in [0, 1]
  std::string name;
  std::size_t successors = 0;   // 0: dense rows; K > 0: sparse rows of K successors each
};

// Largest K of sparse rows: each successor gets at least one of 10^4 probability units.
inline constexpr std::size_t kMaxSuccessors = 1000;

// The target M0: rewards uniform on {0, 0.001, ..., 1}; each transition row from weights
// uniform on {1..1000}, rounded to multiples of 1e-4 summing to exactly 1. The source:
//   gamma: gamma - d (d <= gamma is required);
//   r:     each reward moved by +d or -d (a fair coin), clamped to [0, 1];
//   P:     each row (1 - d) P + d Q, Q a fresh random row;
//   all:   the three, in that order.
// The target depends on (seed, states, actions, gamma) only, so sources made with the same
// seed share one target, and their perturbations are the same draws scaled by d.
// Throws std::invalid_argument unless 0 <= gamma < 1, 0 <= d <= 1 (d <= gamma for gamma and
// all), and differ is known.
MdpPair random_pair(const RandomPairSpec& spec);

// The same pair as a ttql-mdp-pair/1 document, every number as exact decimal text
// (what ttql-gen-pair writes; examples/generated.txt).
std::string random_pair_document(const RandomPairSpec& spec);

// Writes the pair of `spec` to `out` as a ttql-mdp-pair/1 document while drawing it.
// Dense (successors = 0): random_pair_document's bytes. Sparse (successors = K, 1 <= K <=
// min(states, kMaxSuccessors)): sparse rows, in O(K) memory whatever the size. The target's
// row (s, a) has K distinct successors drawn uniformly (Floyd's sampling) and written in
// increasing order, with probabilities of 1 + floor(w_j (10^4 - K) / sum w) units of 10^-4
// for weights w_j uniform on {1..1000}, the rounding remainder one unit each to the first
// successors: each at least 10^-4 and the row summing to exactly 1. Its reward is uniform on
// {0, 0.001, ..., 1}. The source differs as in the dense case, with its draws taken from a
// second engine (seeded with seed XOR 0x9e3779b97f4a7c15) row by row; for P, Q has fresh
// weights on the same K successors, so source rows keep the target's support. The target's
// rows are drawn twice (for the source, written first, then for the target). Throws
// std::invalid_argument as random_pair does, and for K out of range.
void write_random_pair(std::ostream& out, const RandomPairSpec& spec);

// The audit's high-variance family (docs/experiments.md, "Where Theorem 1 fails"): state 0
// absorbs with reward 0, state 1 absorbs with reward 1, and every action of every other
// state pays 1/2 and moves to state 0 or 1 with probability 1/2 each. Source = target.
// Preconditions: states >= 3, actions >= 1, 0 <= gamma < 1.
MdpPair coin_flip_pair(std::size_t states, std::size_t actions, const Rational& gamma);

}  // namespace ttql
