#include "ttql/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ttql/core/excerpt.hpp"
#include "ttql/core/outward_double.hpp"

namespace ttql {

const char* step_size_name(StepSize s) {
  switch (s) {
    case StepSize::analysis: return "analysis";
    case StepSize::algorithm1: return "algorithm1";
    case StepSize::constant: return "constant";
    case StepSize::rescaled_linear: return "rescaled-linear";
  }
  return "?";
}

const char* rule_name(TargetRule r) {
  switch (r) {
    case TargetRule::q_learning: return "q-learning";
    case TargetRule::no_safe: return "no-safe";
    case TargetRule::mnbe_safe: return "mnbe-safe";
    case TargetRule::oracle_safe: return "oracle-safe";
    case TargetRule::sampled_mnbe_safe: return "sampled-mnbe-safe";
  }
  return "?";
}

StepSize parse_step_size(const std::string& t) {
  if (t == "analysis") return StepSize::analysis;
  if (t == "algorithm1") return StepSize::algorithm1;
  if (t == "constant") return StepSize::constant;
  if (t == "rescaled-linear") return StepSize::rescaled_linear;
  throw std::invalid_argument("step size must be analysis, algorithm1, constant or rescaled-linear, not " + quote_text(t));
}

TargetRule parse_rule(const std::string& t) {
  if (t == "q-learning") return TargetRule::q_learning;
  if (t == "no-safe" || t == "ttql") return TargetRule::no_safe;
  if (t == "mnbe-safe" || t == "ttql-safe") return TargetRule::mnbe_safe;
  if (t == "oracle-safe") return TargetRule::oracle_safe;
  if (t == "sampled-mnbe-safe") return TargetRule::sampled_mnbe_safe;
  throw std::invalid_argument("rule must be q-learning, no-safe, mnbe-safe, oracle-safe or sampled-mnbe-safe, not " + quote_text(t));
}

QStarBounds qstar_bounds(const QStarCertificate& cert) {
  QStarBounds b;
  for (std::size_t i = 0; i < cert.size(); ++i) {
    const DoubleBounds e = outward_doubles(cert.enclosure(i));
    b.lo.push_back(e.lo);
    b.hi.push_back(e.hi);
  }
  return b;
}

ErrorBounds mne_bounds(const std::vector<double>& q, const QStarBounds& b) {
  const DoubleBounds e = sup_distance_bounds(q, b.lo, b.hi);
  return {e.lo, e.hi};
}

std::vector<double> real_entries(const SimModel& model, const std::vector<double>& v) {
  if (!model.ragged()) return v;
  std::vector<double> out;
  out.reserve(v.size());
  model.each_real([&](std::size_t sa) { out.push_back(v[sa]); });
  return out;
}

ErrorBounds mne_bounds(const SimModel& model, const std::vector<double>& q, const QStarBounds& b) {
  if (!model.ragged()) return mne_bounds(q, b);
  return mne_bounds(real_entries(model, q), QStarBounds{real_entries(model, b.lo), real_entries(model, b.hi)});
}

namespace {

// max_sa |q(s,a) - r(s,a) - gamma v(s'_sa)|: the Bellman error of q estimated from one draw per (s,a).
double sampled_mnbe(const SimModel& m, const std::vector<double>& q, const std::vector<double>& v,
                    const std::vector<std::uint32_t>& draws) {
  double worst = 0;
  m.each_real([&](std::size_t sa) { worst = std::max(worst, std::fabs(q[sa] - (m.reward[sa] + m.gamma * v[draws[sa]]))); });
  return worst;
}

double step_size(StepSize s, std::size_t n, std::size_t steps, double gamma) {
  switch (s) {
    case StepSize::analysis: return 1.0 / static_cast<double>(n);
    case StepSize::algorithm1: return 1.0 / static_cast<double>(n + 1);
    case StepSize::constant: return 1.0 / static_cast<double>(steps);
    case StepSize::rescaled_linear: return 1.0 / (1.0 + (1.0 - gamma) * static_cast<double>(n));
  }
  return 0;
}

}  // namespace

std::vector<StepRecord> run_ttql(const SimModel& model, const QStarBounds& qstar, const RunConfig& c,
                                 double mnbe_source) {
  const std::size_t SA = model.pairs();
  if (c.q0.size() != SA) throw std::invalid_argument("Q_0 has the wrong size");
  const bool transfer = c.rule != TargetRule::q_learning;
  if (transfer && (!c.q_source || c.q_source->size() != SA)) throw std::invalid_argument("the transfer rules need Q_source");
  const bool need_mnbe = c.record_mnbe || c.rule == TargetRule::mnbe_safe;
  // E_n over the real (s, a): Q*'s bounds there taken once.
  const bool ragged = model.ragged();
  const QStarBounds real_qstar = ragged ? QStarBounds{real_entries(model, qstar.lo), real_entries(model, qstar.hi)} : QStarBounds{};
  auto error_of = [&](const std::vector<double>& x) { return ragged ? mne_bounds(real_entries(model, x), real_qstar) : mne_bounds(x, qstar); };
  const ErrorBounds source_error = transfer ? error_of(*c.q_source) : ErrorBounds{0, 0};

  Rng rng(c.seed);
  std::vector<double> q = c.q0, v_target, v_source;
  std::vector<std::uint32_t> draws(SA);
  if (transfer) state_values(model, *c.q_source, v_source);
  std::vector<StepRecord> records(c.steps + 1);
  for (std::size_t n = 0;; ++n) {
    StepRecord& rec = records[n];
    rec.error = error_of(q);
    if (need_mnbe) rec.mnbe = mnbe(model, q);
    // This step's draws, in (s,a) order over the real choices: the same stream for every rule.
    model.each_real([&](std::size_t sa) { draws[sa] = model.sample(sa, rng); });
    state_values(model, q, v_target);
    // The target of the update that starts from Q_n.
    switch (c.rule) {
      case TargetRule::q_learning: rec.transferred = false; break;
      case TargetRule::no_safe: rec.transferred = true; break;
      case TargetRule::mnbe_safe: rec.transferred = mnbe_source <= rec.mnbe; break;
      case TargetRule::oracle_safe: rec.transferred = source_error.upper <= rec.error.lower; break;
      case TargetRule::sampled_mnbe_safe:
        rec.transferred = sampled_mnbe(model, *c.q_source, v_source, draws) <= sampled_mnbe(model, q, v_target, draws);
        break;
    }
    if (rec.transferred) {
      const DoubleBounds beta = quotient_bounds({source_error.lower, source_error.upper}, {rec.error.lower, rec.error.upper});
      rec.beta_lower = beta.lo;
      rec.beta_upper = beta.hi;
    }
    if (n == c.steps) break;
    const double alpha = step_size(c.step_size, n + 1, c.steps, model.gamma);
    const std::vector<double>& v = rec.transferred ? v_source : v_target;
    model.each_real([&](std::size_t sa) {
      const double target = model.reward[sa] + model.gamma * v[draws[sa]];
      q[sa] = (1 - alpha) * q[sa] + alpha * target;
    });
    for (std::size_t s = 0; ragged && s < model.states; ++s)
      for (std::size_t a = model.choices(s); a < model.actions; ++a) q[s * model.actions + a] = q[s * model.actions + model.choices(s) - 1];
  }
  return records;
}

TransferCounts count_transfers(const std::vector<StepRecord>& records) {
  TransferCounts t;
  for (std::size_t n = 0; n + 1 < records.size(); ++n) {
    const StepRecord& r = records[n];
    if (!r.transferred) continue;
    ++t.transfers;
    if (r.beta_lower > 1) ++t.beta_above_1;
    else if (r.beta_upper > 1) ++t.beta_maybe_above_1;
  }
  return t;
}

}  // namespace ttql
