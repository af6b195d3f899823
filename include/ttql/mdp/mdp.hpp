// Finite discounted MDPs with exact rational data, and the `ttql-mdp-pair/1` reader.
#pragma once
#include "ttql/core/rational.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ttql/core/compact_rational.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/shared_vector.hpp"

namespace ttql {

struct Transition {
  std::size_t next;
  CompactRational probability;  // > 0; 16 bytes, no allocation for a short decimal
  bool operator==(const Transition&) const = default;
};

// The rows of a transition function, shared by the Mdp copies made from it (corner MDPs).
using TransitionRows = SharedVector<std::vector<Transition>>;

// (S, A, P, r, gamma). Row (s, a) lives at index s * actions + a.
// Invariants (established by the reader, assumed by every solver): 0 <= gamma < 1, every
// row is sorted by `next`, has no zero entries and sums to exactly 1.
// Per-state choice sets: state s has k(s) real choices, 1 <= k(s) <= A (`choices(s)`). The
// model is always held rectangular: a choice a >= k(s) is an alias, an exact copy (row and
// reward) of choice k(s) - 1. That changes no certified quantity (docs/input-format.md,
// "States with fewer choices"): an alias has the Bellman equation of the choice it copies.
struct Mdp {
  std::size_t states = 0, actions = 0;
  Rational gamma;
  SharedVector<Rational> reward;  // r(s, a) at s * actions + a
  TransitionRows rows;
  // k(s) per state; empty when every state has A choices (a rectangular model). Never all A.
  SharedVector<std::uint32_t> choice_counts;

  std::size_t pairs() const { return states * actions; }
  // k(s): the real choices of state s are 0 .. k(s) - 1.
  std::size_t choices(std::size_t s) const { return choice_counts.empty() ? actions : choice_counts[s]; }
  bool ragged() const { return !choice_counts.empty(); }
  // The number of real (s, a): sum over s of k(s).
  std::size_t real_pairs() const;
  // Whether row s * actions + a is a real choice (a < k(s)), not an alias.
  bool real(std::size_t s, std::size_t a) const { return a < choices(s); }
  std::size_t nonzeros() const;
  bool operator==(const Mdp& other) const;
};

// Sets m's rewards and rows from the real choices only, state by state (state s's k(s) =
// counts[s] choices in order; reward.size() == rows.size() == sum of counts), padding each
// state to m.actions choices with copies of its last choice, and sets m.choice_counts (none if
// every count is m.actions). Precondition: counts.size() == m.states, 1 <= counts[s] <= m.actions.
void set_choices(Mdp& m, std::vector<Rational> reward, std::vector<std::vector<Transition>> rows, std::vector<std::uint32_t> counts);

// What --normalize did: the rows it rescaled (exact sum not 1) and the largest |sum - 1|,
// under the tolerance it was given.
struct NormalizationRecord {
  std::uint64_t rows_rescaled = 0;
  Rational largest_deviation = 0, tolerance = 0;
  bool operator==(const NormalizationRecord&) const = default;
};

struct MdpPair {
  std::string name;   // from the file, or the file's stem
  bool normalized = false;  // rows were rescaled by --normalize
  NormalizationRecord normalization;  // with normalized: what it did (both MDPs)
  Mdp source, target;
};

// Lets the target hold the source's rows and rewards where they are equal (a pair differing
// in r or gamma only then keeps one copy of P).
void share_equal_components(MdpPair& pair);

// --normalize's default tolerance, 10^-6: rounding in a file's decimals, not a wrong row.
inline const Rational kDefaultNormalizeTolerance = Rational(1) / Rational(1000000);

struct ParseOptions {
  bool normalize = false;     // rescale rows to sum 1 instead of rejecting them
  std::string default_name;   // used when the document has no "name"
  // With normalize: a row whose exact sum is further from 1 than this is refused, not rescaled.
  Rational normalize_tolerance = kDefaultNormalizeTolerance;
};


// --normalize's rule for one row whose exact sum is `sum` (at `pointer`): throws InputError if
// sum is 0 or |sum - 1| > tolerance; otherwise, if sum != 1, counts the row in `record`.
void check_normalizable(const Rational& sum, const Rational& tolerance, const std::string& pointer,
                        NormalizationRecord& record);

// The reasons the pair readers give (at /source/reward/s, resp. /target/reward/s) for a state
// without choices, and for a target state whose choice count differs from the source's.
std::string no_choice_reason(std::size_t state);
std::string choice_mismatch_reason(std::size_t state, std::size_t target_choices, std::size_t source_choices);

// Reads a number given either as a JSON number or as a string ("1/3", "2.5e-3").
Rational read_rational(const JsonValue& value, const std::string& pointer);

// max over (s,a) of |r(s,a)|.
Rational reward_sup_norm(const Mdp& m);
// true iff every reward lies in [0, 1], the paper's standing assumption.
bool rewards_in_unit_interval(const Mdp& m);

}  // namespace ttql
