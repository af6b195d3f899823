// Target transfer Q-learning (the paper's Algorithm 1) with a generative model, the
// error-ratio safe condition (Algorithm 2), and plain Q-learning, recorded step by step.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ttql/solve/qstar.hpp"
#include "ttql/sim/simulation.hpp"

namespace ttql {

// The paper's step size is inconsistent (docs/experiments.md):
//   analysis:   Q_n = (1 - 1/n) Q_{n-1} + (1/n) target, n = 1, 2, ... (Theorem 1's proof; default)
//   algorithm1: alpha_t = 1/(t+1), t = 1, 2, ... (Algorithm 1, line 2): Q_0 counts as one sample
//   constant:   alpha = 1/N for all N steps (Algorithm 1's update line read literally)
// and a baseline the paper does not use:
//   rescaled_linear: alpha_n = 1/(1 + (1 - gamma) n), n = 1, 2, ... (Wainwright 2019), which
//                    avoids the n^-(1-gamma) slowness of 1/n for Q-learning.
enum class StepSize { analysis, algorithm1, constant, rescaled_linear };

// Which target the update that starts from Q_n uses (Q_source or Q_n):
//   q_learning:        Q_n always.
//   no_safe:           Q_source always ("TTQL without the safe condition"; alias "ttql").
//   mnbe_safe:         Q_source iff MNBE(Q_source) <= MNBE(Q_n), both on the target's model P
//                      (Algorithm 2; alias "ttql-safe"). It needs P, which a model-free learner lacks.
//   oracle_safe:       Q_source iff beta_hat_n = Delta / E_n <= 1 is certain from the certified
//                      bounds (Delta.upper <= E_n.lower): Theorem 4's condition, which needs Q*.
//   sampled_mnbe_safe: Algorithm 2 with each Bellman error estimated from the step's own draws,
//                      max |Q(s,a) - r(s,a) - gamma max_a' Q(s'_n, a')| (model-free, not sound).
enum class TargetRule { q_learning, no_safe, mnbe_safe, oracle_safe, sampled_mnbe_safe };

const char* step_size_name(StepSize s);
const char* rule_name(TargetRule r);
// Throw std::invalid_argument naming the accepted values. parse_rule also accepts the
// names of earlier versions, "ttql" (no_safe) and "ttql-safe" (mnbe_safe).
StepSize parse_step_size(const std::string& text);
TargetRule parse_rule(const std::string& text);

// Outward double bounds lo <= Q*(i) <= hi from a certified Q* (the target's).
struct QStarBounds {
  std::vector<double> lo, hi;
};
QStarBounds qstar_bounds(const QStarCertificate& cert);

// Rigorous bounds on MNE(q) = max_i |q(i) - Q*(i)| for the double vector q (exactly as
// stored) and Q* within `b`: lower <= MNE(q) <= upper.
struct ErrorBounds {
  double lower, upper;
};
ErrorBounds mne_bounds(const std::vector<double>& q, const QStarBounds& b);
// The same over the real (s, a) of `model` only (SimModel::each_real): an alias entry of q
// is not measured. Equal to mne_bounds(q, b) for a rectangular model.
ErrorBounds mne_bounds(const SimModel& model, const std::vector<double>& q, const QStarBounds& b);
// The entries of v (S*A of them) at the real (s, a) of `model`, in index order.
std::vector<double> real_entries(const SimModel& model, const std::vector<double>& v);

struct RunConfig {
  std::uint64_t seed = 1;
  std::size_t steps = 1000;
  StepSize step_size = StepSize::analysis;
  TargetRule rule = TargetRule::q_learning;
  std::vector<double> q0;                        // Q_0, S*A entries
  const std::vector<double>* q_source = nullptr;  // required by the transfer rules
  bool record_mnbe = true;                        // MNBE(Q_n) costs O(nonzeros) per step
};

// What step n (n = 0 .. N) records: Q_n's error and Bellman error, and the target chosen
// for the update that starts from Q_n, with beta_n = MNE(Q_target) / E_n as Theorem 1
// defines it (upper bound; q_learning: exactly 1).
struct StepRecord {
  ErrorBounds error;   // E_n = MNE(Q_n)
  double mnbe = 0;     // MNBE(Q_n) (0 when not recorded)
  bool transferred = false;  // the safe-condition flag: Q_source was the target
  double beta_upper = 1, beta_lower = 1;
};

// Runs N synchronous updates: at every step, one s' ~ P(.|s,a) for every real (s,a) (in
// index order), and returns the records of Q_0 .. Q_N. mnbe_source = MNBE(Q_source) on this
// model (mnbe_safe). Deterministic in the seed; the draws do not depend on the rule (common
// random numbers). On a ragged model only the real choices act: the maxima, E_n, beta_n and
// the Bellman errors are over a < k(s), and after each update an alias entry of Q is set to
// the entry of the choice it copies (Q_0's aliases are never read).
std::vector<StepRecord> run_ttql(const SimModel& model, const QStarBounds& qstar, const RunConfig& config,
                                 double mnbe_source = 0);

// The transfers of a run (the updates from Q_0 .. Q_{N-1} that used Q_source) and how many of
// them had beta_n = MNE(Q_source) / E_n > 1, which Theorem 1 excludes: certainly (its lower
// bound exceeds 1) or possibly (only its upper bound does).
struct TransferCounts {
  std::size_t transfers = 0, beta_above_1 = 0, beta_maybe_above_1 = 0;
};
TransferCounts count_transfers(const std::vector<StepRecord>& records);

}  // namespace ttql
