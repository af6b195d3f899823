// What TTQL's runs need from an MDP: a portable seeded random source, an alias-table
// sampler for s' ~ P(.|s,a), and the model's expectations in double precision.
// Runs are simulations, not certificates: they use round-to-nearest doubles converted from
// the exact input (each probability and reward within half an ulp). Rigorous claims about
// a run (its error E_n, Theorem 1's right-hand side) are bounded separately (run.hpp).
#pragma once
#include <cstdint>
#include <vector>

#include "ttql/mdp/mdp.hpp"

namespace ttql {

// xoshiro256** seeded by splitmix64: specified bit for bit, so one seed gives one run on
// every machine and compiler (the standard library's distributions are not specified).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  // Uniform on [0, 1): the top 53 bits of next() times 2^-53.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform on {0, .., m-1} (m >= 1) by the multiply-high method (bias below m / 2^64).
  std::uint32_t below(std::uint32_t m) {
    return static_cast<std::uint32_t>((static_cast<unsigned __int128>(next()) * m) >> 64);
  }

 private:
  std::uint64_t s_[4];
};

// The seed of run r of an experiment with base seed b: splitmix64(b + r), recorded in outputs.
std::uint64_t run_seed(std::uint64_t base, std::uint64_t run);

struct SimModel {
  std::size_t states = 0, actions = 0;
  double gamma = 0;
  std::vector<double> reward;          // index s*A + a
  // Row (s,a) is entries [start[sa], start[sa+1]) of next/prob/alias_prob/alias_next.
  std::vector<std::size_t> start;
  std::vector<std::uint32_t> next;
  std::vector<double> prob;
  std::vector<double> alias_prob;      // Walker/Vose: keep column j with this probability
  std::vector<std::uint32_t> alias_next;  // else jump to this state

  // k(s) per state for a ragged model (Mdp::choice_counts); empty: every state has `actions`.
  // The runs act on the real choices a < k(s) only: an alias (a copy of choice k(s) - 1) is
  // never drawn, updated from a draw, maximised over or measured.
  std::vector<std::uint32_t> choice_counts;

  std::size_t pairs() const { return states * actions; }
  std::size_t choices(std::size_t s) const { return choice_counts.empty() ? actions : choice_counts[s]; }
  bool ragged() const { return !choice_counts.empty(); }
  // Calls f(sa) for every real (s, a), in index order (every sa when rectangular).
  template <class F>
  void each_real(F&& f) const {
    if (choice_counts.empty()) {
      for (std::size_t sa = 0; sa < pairs(); ++sa) f(sa);
      return;
    }
    for (std::size_t s = 0; s < states; ++s)
      for (std::size_t a = 0; a < choice_counts[s]; ++a) f(s * actions + a);
  }
  // One draw of s' ~ P(.|s,a) for row sa = s*A + a.
  std::uint32_t sample(std::size_t sa, Rng& rng) const {
    const std::size_t b = start[sa];
    const std::uint32_t j = rng.below(static_cast<std::uint32_t>(start[sa + 1] - b));
    return rng.uniform() < alias_prob[b + j] ? next[b + j] : alias_next[b + j];
  }
};

SimModel make_sim_model(const Mdp& m);

// v[s] = max over the real choices a < k(s) of q[s*A + a].
void state_values(const SimModel& m, const std::vector<double>& q, std::vector<double>& v);
// MNBE(q) = max_{s,a} |q(s,a) - (r(s,a) + gamma sum_s' P(s'|s,a) max_a' q(s',a'))|, in doubles,
// over the real (s, a) (and the real a' of the max).
double mnbe(const SimModel& m, const std::vector<double>& q);

}  // namespace ttql
