#include "ttql/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ttql/core/rounding.hpp"

namespace ttql {

const char* step_size_name(StepSize s) {
  switch (s) {
    case StepSize::analysis: return "analysis";
    case StepSize::algorithm1: return "algorithm1";
    case StepSize::constant: return "constant";
  }
  return "?";
}

const char* rule_name(TargetRule r) {
  switch (r) {
    case TargetRule::q_learning: return "q-learning";
    case TargetRule::transfer: return "ttql";
    case TargetRule::transfer_safe: return "ttql-safe";
  }
  return "?";
}

StepSize parse_step_size(const std::string& t) {
  if (t == "analysis") return StepSize::analysis;
  if (t == "algorithm1") return StepSize::algorithm1;
  if (t == "constant") return StepSize::constant;
  throw std::invalid_argument("step size must be analysis, algorithm1 or constant, not \"" + t + "\"");
}

TargetRule parse_rule(const std::string& t) {
  if (t == "q-learning") return TargetRule::q_learning;
  if (t == "ttql") return TargetRule::transfer;
  if (t == "ttql-safe") return TargetRule::transfer_safe;
  throw std::invalid_argument("rule must be q-learning, ttql or ttql-safe, not \"" + t + "\"");
}

QStarBounds qstar_bounds(const QStarCertificate& cert) {
  QStarBounds b;
  for (std::size_t i = 0; i < cert.size(); ++i) {
    const RatInterval e = cert.enclosure(i);
    b.lo.push_back(to_double_down(e.lo));
    b.hi.push_back(to_double_up(e.hi));
  }
  return b;
}

ErrorBounds mne_bounds(const std::vector<double>& q, const QStarBounds& b) {
  UpwardRoundingScope up;
  ErrorBounds e{0, 0};
  for (std::size_t i = 0; i < q.size(); ++i) {
    // |q - x| over x in [lo, hi]: at most max(q - lo, hi - q), at least the distance to [lo, hi].
    e.upper = std::max(e.upper, std::max(sub_up(q[i], b.lo[i]), sub_up(b.hi[i], q[i])));
    e.lower = std::max(e.lower, std::max({sub_down(q[i], b.hi[i]), sub_down(b.lo[i], q[i]), 0.0}));
  }
  return e;
}

std::vector<StepRecord> run_ttql(const SimModel& model, const QStarBounds& qstar, const RunConfig& c,
                                 double mnbe_source) {
  const std::size_t SA = model.pairs();
  if (c.q0.size() != SA) throw std::invalid_argument("Q_0 has the wrong size");
  const bool transfer = c.rule != TargetRule::q_learning;
  if (transfer && (!c.q_source || c.q_source->size() != SA)) throw std::invalid_argument("the transfer rules need Q_source");
  const bool need_mnbe = c.record_mnbe || c.rule == TargetRule::transfer_safe;
  const ErrorBounds source_error = transfer ? mne_bounds(*c.q_source, qstar) : ErrorBounds{0, 0};

  Rng rng(c.seed);
  std::vector<double> q = c.q0, v_target, v_source;
  if (transfer) state_values(model, *c.q_source, v_source);
  std::vector<StepRecord> records(c.steps + 1);
  for (std::size_t n = 0;; ++n) {
    StepRecord& rec = records[n];
    rec.error = mne_bounds(q, qstar);
    if (need_mnbe) rec.mnbe = mnbe(model, q);
    // The target of the update that starts from Q_n (Algorithm 2 decides with MNBE).
    rec.transferred = c.rule == TargetRule::transfer || (c.rule == TargetRule::transfer_safe && mnbe_source <= rec.mnbe);
    if (rec.transferred) {
      UpwardRoundingScope up;
      rec.beta_upper = rec.error.lower > 0 ? div_up(source_error.upper, rec.error.lower) : INFINITY;
      rec.beta_lower = div_down(source_error.lower, rec.error.upper);
    }
    if (n == c.steps) break;
    const double alpha = c.step_size == StepSize::analysis     ? 1.0 / static_cast<double>(n + 1)
                         : c.step_size == StepSize::algorithm1 ? 1.0 / static_cast<double>(n + 2)
                                                               : 1.0 / static_cast<double>(c.steps);
    const std::vector<double>* v = &v_source;
    if (!rec.transferred) {
      state_values(model, q, v_target);
      v = &v_target;
    }
    for (std::size_t sa = 0; sa < SA; ++sa) {
      const double target = model.reward[sa] + model.gamma * (*v)[model.sample(sa, rng)];
      q[sa] = (1 - alpha) * q[sa] + alpha * target;
    }
  }
  return records;
}

}  // namespace ttql
