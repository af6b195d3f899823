#include "ttql/sim/experiment.hpp"

#include <chrono>
#include <cstdint>
#include <stdexcept>

#include "ttql/core/parallel.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/rounding.hpp"

namespace ttql {
namespace {

// What a curve runs: its rule, step size, and whether it starts from (or transfers) a source.
struct CurveSpec {
  std::size_t source = SIZE_MAX;  // index into the sources, SIZE_MAX for the shared baselines
  TargetRule rule = TargetRule::q_learning;
  StepSize step_size = StepSize::analysis;
  bool q0_from_source = false;
};

// The sources of one generated target: one per (panel, distance).
struct Source {
  std::size_t panel;
  Rational distance;
  Mdp mdp;
  std::vector<double> q;
  ErrorBounds delta{0, 0};
  double mnbe = 0;
};

// Paper names: M11..M13 (gamma), M21.. (r), M31.. (P), M4, M5, .. (all).
std::vector<std::string> source_labels(const ExperimentConfig& config) {
  std::vector<std::string> labels;
  std::size_t count[4] = {0, 0, 0, 0};
  for (const auto& panel : config.panels)
    for (const auto& d : panel.distances) {
      const int row = panel.differ == "gamma" ? 1 : panel.differ == "r" ? 2 : panel.differ == "P" ? 3 : 0;
      std::string label = row ? "M" + std::to_string(row) + std::to_string(++count[row]) : "M" + std::to_string(4 + count[0]++);
      labels.push_back(label + " (" + panel.differ + ", d=" + to_decimal_string(d) + ")");
    }
  return labels;
}

Curve named_curve(std::string panel, std::string label, std::string source, std::string kind) {
  Curve c;
  c.panel = std::move(panel);
  c.label = std::move(label);
  c.source = std::move(source);
  c.kind = std::move(kind);
  return c;
}

// The curves of an experiment, empty of data, and what each runs.
void plan_curves(const ExperimentConfig& config, std::vector<Curve>& curves, std::vector<CurveSpec>& specs) {
  const std::size_t N1 = config.steps + 1;
  auto add = [&](Curve c, CurveSpec spec) {
    c.step_size = spec.step_size;
    c.rule = spec.rule;
    c.error = StepStats(N1);
    c.mean_error_lower.assign(N1, 0);
    c.runs_transferred.assign(N1, 0);
    c.runs_beta_above_1.assign(N1, 0);
    curves.push_back(std::move(c));
    specs.push_back(spec);
  };
  add(named_curve("all", "Q-learning", "", "q-learning"), CurveSpec{SIZE_MAX, TargetRule::q_learning, config.step_size, false});
  if (config.rescaled_baseline && config.step_size != StepSize::rescaled_linear)
    add(named_curve("all", "Q-learning rescaled-linear", "", "q-learning"),
        CurveSpec{SIZE_MAX, TargetRule::q_learning, StepSize::rescaled_linear, false});
  const std::vector<std::string> labels = source_labels(config);
  std::size_t i = 0;
  for (const auto& panel : config.panels)
    for (const auto& d : panel.distances) {
      for (TargetRule rule : panel.rules) {
        Curve c = named_curve(panel.id, labels[i] + " " + rule_name(rule), labels[i], "rule");
        c.differ = panel.differ;
        c.distance = d;
        add(std::move(c), CurveSpec{i, rule, config.step_size, false});
      }
      if (config.from_source_baseline) {
        Curve c = named_curve(panel.id, labels[i] + " Q-learning from Q_source", labels[i], "q-from-source");
        c.differ = panel.differ;
        c.distance = d;
        add(std::move(c), CurveSpec{i, TargetRule::q_learning, config.step_size, true});
      }
      ++i;
    }
}

}  // namespace

double Curve::delta_mean() const {
  double sum = 0;
  for (const auto& r : runs) sum += r.delta.upper;
  return runs.empty() ? 0 : sum / static_cast<double>(runs.size());
}

std::size_t above_from(const Curve& a, const Curve& b) {
  const std::size_t N = a.error.steps() - 1;
  if (N == 0 || b.error.steps() != a.error.steps() || !(a.error.mean(N) > b.error.mean(N))) return 0;
  std::size_t n = N;
  while (n > 1 && a.error.mean(n - 1) > b.error.mean(n - 1)) --n;
  return n;
}

ExperimentResult run_experiment(const ExperimentConfig& config, std::ostream* progress) {
  if (config.targets < 1 || config.targets > kMaxTargetsOrSeeds || config.seeds < 1 || config.seeds > kMaxTargetsOrSeeds)
    throw std::invalid_argument("targets and seeds must be in [1, " + std::to_string(kMaxTargetsOrSeeds) + "]");
  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] { return static_cast<long>(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()); };
  ExperimentResult result{config, {}};
  std::vector<CurveSpec> specs;
  plan_curves(config, result.curves, specs);
  std::vector<Curve>& curves = result.curves;
  const std::size_t N1 = config.steps + 1, T = config.targets, K = config.seeds;
  for (auto& c : curves) c.runs.resize(T * K);

  for (std::size_t t = 0; t < T; ++t) {
    // Sources: one per (panel, distance); the target is the same in every generated pair.
    std::vector<Source> sources;
    Mdp target;
    for (std::size_t p = 0; p < config.panels.size(); ++p)
      for (const auto& d : config.panels[p].distances) {
        RandomPairSpec spec = config.target;
        spec.seed = config.target.seed + t;
        spec.differ = config.panels[p].differ;
        spec.distance = d;
        MdpPair pair = random_pair(spec);
        target = std::move(pair.target);
        sources.push_back(Source{p, d, std::move(pair.source), {}, {0, 0}, 0});
      }
    const QStarCertificate target_cert = certify_qstar(target, SolveMode::automatic);
    const QStarBounds bounds = qstar_bounds(target_cert);
    const SimModel model = make_sim_model(target);
    parallel_for(sources.size(), default_workers(), [&](std::size_t i) {
      const QStarCertificate c = certify_qstar(sources[i].mdp, SolveMode::automatic);
      for (std::size_t k = 0; k < c.size(); ++k) sources[i].q.push_back(to_double_nearest(c.q_hat(k)));
      sources[i].delta = mne_bounds(model, sources[i].q, bounds);
      sources[i].mnbe = mnbe(model, sources[i].q);
    });
    if (progress)
      *progress << "ttql-certify experiment: target " << t + 1 << "/" << T << " (generator seed " << config.target.seed + t
                << "): Q* certified for it and " << sources.size() << " sources (" << elapsed() << " s)\n";

    const std::vector<double> q0(model.pairs(), to_double_nearest(config.q0));
    std::vector<std::vector<double>> seed_sum(curves.size(), std::vector<double>(N1, 0));
    for (std::size_t k = 0; k < K; ++k) {
      std::vector<std::vector<StepRecord>> records(curves.size());
      parallel_for(curves.size(), default_workers(), [&](std::size_t j) {
        const CurveSpec& spec = specs[j];
        const Source* src = spec.source == SIZE_MAX ? nullptr : &sources[spec.source];
        RunConfig rc;
        rc.seed = config.seed + k;
        rc.steps = config.steps;
        rc.step_size = spec.step_size;
        rc.rule = spec.rule;
        rc.q0 = spec.q0_from_source ? src->q : q0;
        rc.q_source = spec.rule == TargetRule::q_learning ? nullptr : &src->q;
        rc.record_mnbe = false;
        records[j] = run_ttql(model, bounds, rc, src ? src->mnbe : 0);
      });
      // Folded in curve order, so the means do not depend on which thread finished first.
      for (std::size_t j = 0; j < curves.size(); ++j) {
        Curve& c = curves[j];
        const std::vector<StepRecord>& rec = records[j];
        std::vector<double> upper(N1);
        for (std::size_t n = 0; n < N1; ++n) {
          upper[n] = rec[n].error.upper;
          c.mean_error_lower[n] += rec[n].error.lower / static_cast<double>(T * K);
          c.runs_transferred[n] += rec[n].transferred;
          c.runs_beta_above_1[n] += rec[n].transferred && rec[n].beta_lower > 1;
          seed_sum[j][n] += upper[n];
        }
        const bool transfers = specs[j].rule != TargetRule::q_learning;
        c.runs[t * K + k] = RunSummary{config.target.seed + t, config.seed + k,
                                       transfers || specs[j].q0_from_source ? sources[specs[j].source].delta : ErrorBounds{0, 0},
                                       rec[config.steps].error, count_transfers(rec)};
        if (T == 1) c.error.add(upper);
      }
      const std::size_t done = t * K + k + 1;
      if (progress && (T * K <= 20 || done % ((T * K + 19) / 20) == 0 || done == T * K))
        *progress << "ttql-certify experiment: " << done << "/" << T * K << " (target, seed) runs of " << curves.size()
                  << " curves, " << config.steps << " steps (" << elapsed() << " s)\n";
    }
    if (T > 1)
      for (std::size_t j = 0; j < curves.size(); ++j) {
        for (auto& x : seed_sum[j]) x /= static_cast<double>(K);
        curves[j].error.add(seed_sum[j]);
      }
  }
  return result;
}

TransferCounts total_transfers(const Curve& c) {
  TransferCounts t;
  for (const auto& run : c.runs) {
    t.transfers += run.transfers.transfers;
    t.beta_above_1 += run.transfers.beta_above_1;
    t.beta_maybe_above_1 += run.transfers.beta_maybe_above_1;
  }
  return t;
}

}  // namespace ttql
