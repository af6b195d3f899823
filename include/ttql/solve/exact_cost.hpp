// A prediction, before any work, of what exact mode (solve_exact) costs on an MDP: how
// `--mode auto` chooses between exact and enclosure mode, and when `--mode exact` is refused.
#pragma once
#include <cstddef>
#include <string>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

struct ExactCost {
  // B: bits of the largest integer of the exact system (I - gamma P_pi) v = r_pi scaled to
  // integers, about: max over (s, a) of bits(gamma's larger part) + bits(the row's common
  // denominator) + bits(r's numerator) + bits(r's denominator).
  std::size_t entry_bits = 0;
  // n^2 (n + T/n) B^1.5 for n states and T transitions: the p-adic solve's lifting steps and
  // the backups' products both grow with n (the solution's size, about n B bits) times n^2
  // (n + T/n) word operations, and GMP's products of such numbers are superlinear. Measured
  // (docs/benchmarks.md) at about 10^10 per second on the 2 shared cores of the build machine
  // (200x4 at gamma = 9/10: 9.4e9, 0.7 s; at 1e-30: 6.2e10, 6.5 s).
  double work = 0;
};

// Reads every number of m once; stops adding up B past 10^8 bits (then work is huge anyway).
ExactCost predict_exact_cost(const Mdp& m);

// `--mode auto` solves exactly iff m.states <= kAutoExactMaxStates (qstar.hpp) and the
// predicted work is at most this (about 5 s); else enclosure mode.
inline constexpr double kAutoExactMaxWork = 5e10;
// `--mode exact` is refused (exit 2) above this predicted work (about 10 minutes).
inline constexpr double kExactMaxWork = 6e12;

// The reason auto does not solve m exactly, or "" if it does (for stderr).
std::string auto_enclosure_reason(const Mdp& m, std::size_t auto_max_states);

// For `--mode exact`: throws std::invalid_argument (exit 2) naming the limit when m has more
// than kExactMaxStates states or its predicted work is above kExactMaxWork.
void check_exact_feasible(const Mdp& m);

}  // namespace ttql
