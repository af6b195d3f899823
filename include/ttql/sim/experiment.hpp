// The paper's experiments (Section "Experiment", Figure 1): a random target M0, sources that
// differ from it in gamma, r, P or all three at increasing distances, and TTQL runs from
// each source next to plain Q-learning (docs/experiments.md).
#pragma once
#include "ttql/core/rational.hpp"

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/mdp/random_mdp.hpp"
#include "ttql/sim/bands.hpp"
#include "ttql/sim/run.hpp"

namespace ttql {

// The largest number of targets, and of seeds, an experiment accepts.
inline constexpr std::size_t kMaxTargetsOrSeeds = 1000;

struct PanelConfig {
  std::string id, title;
  std::string differ;                  // gamma | r | P | all
  std::vector<Rational> distances;    // one source per distance
  std::vector<TargetRule> rules;       // transfer rules run from each source
};

struct ExperimentConfig {
  std::size_t steps = 10000;
  std::uint64_t seed = 1;              // sampling seeds seed, seed + 1, ..: one stream per seed shared by every curve
  StepSize step_size = StepSize::analysis;
  Rational q0 = 0;                    // Q_0(s, a) for every (s, a)
  RandomPairSpec target;               // its differ/distance are unused
  std::vector<PanelConfig> panels;
  std::size_t targets = 1;             // generated targets: generator seeds target.seed + t, t < targets
  std::size_t seeds = 1;               // sampling seeds per target
  bool rescaled_baseline = true;       // also Q-learning with rescaled-linear steps (if step_size is not that)
  bool from_source_baseline = true;    // also Q-learning started from Q_source, per source
};

// The transfer rules every panel runs unless its config names others.
std::vector<TargetRule> all_transfer_rules();
// The six panels of Figure 1 (docs/experiments.md lists the values).
ExperimentConfig default_experiment_config();
// Reads a ttql-experiment/1 document. Throws InputError (JSON pointer, reason).
ExperimentConfig parse_experiment_config(const JsonValue& doc);

// One run of one curve: which target and seed, and what it did.
struct RunSummary {
  std::uint64_t target_seed = 0, sampling_seed = 0;
  ErrorBounds delta{0, 0};             // MNE(Q_source) on this target (0 for Q-learning)
  ErrorBounds final_error{0, 0};       // E_N
  TransferCounts transfers;
};

struct Curve {
  std::string panel, label;            // label e.g. "M11 (gamma, d=0.01) oracle-safe" or "Q-learning"
  std::string source;                  // "M11 (gamma, d=0.01)", empty for the shared baselines
  std::string kind;                    // rule | q-from-source | q-learning
  TargetRule rule = TargetRule::q_learning;
  StepSize step_size = StepSize::analysis;
  std::string differ;
  Rational distance;
  // Per step n = 0 .. N over the runs: mean and 95% t-interval of the certified upper bounds
  // on E_n. Units: runs if there is one target, else per-target means over the seeds.
  StepStats error;
  std::vector<double> mean_error_lower;    // mean of the certified lower bounds on E_n
  std::vector<std::size_t> runs_transferred;  // runs whose update from Q_n used Q_source
  std::vector<std::size_t> runs_beta_above_1;  // ... with beta_n certainly above 1
  std::vector<RunSummary> runs;        // target-major, then seed
  double delta_mean() const;           // mean over targets of the upper bounds on Delta
};

struct ExperimentResult {
  ExperimentConfig config;
  std::vector<Curve> curves;           // curves[0] is Q-learning, shared by every panel
};

// For each target: generates the pairs, certifies Q* of the target and of each source, runs
// every curve for every seed (spread over the cores) and folds the runs into the curves.
// `progress` (may be null) gets a line per target and per twentieth of the runs.
ExperimentResult run_experiment(const ExperimentConfig& config, std::ostream* progress);

// The first step n >= 1 from which curve a's mean error stays above b's up to N, or 0 if
// a's mean is not above b's at N (the "crossing" of docs/experiments.md).
std::size_t above_from(const Curve& a, const Curve& b);
// The transfers of every run of the curve, summed.
TransferCounts total_transfers(const Curve& c);

// gnuplot is needed for the figures and is missing or failed (not a bug: exit 2).
struct PlotterError : UsageError {
  using UsageError::UsageError;
};

// Its files and figures: figures/experiment_output.hpp.

}  // namespace ttql
