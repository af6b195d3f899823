#include "ttql/documents/experiment_document.hpp"

#include <cctype>

#include "ttql/core/rational.hpp"

namespace ttql {

std::string label_token(const std::string& label) {
  std::string t;
  for (char ch : label) {
    if (std::isalnum(static_cast<unsigned char>(ch))) t += ch;
    else if (!t.empty() && t.back() != '-') t += '-';
  }
  while (!t.empty() && t.back() == '-') t.pop_back();
  return t;
}

Json experiment_config_json(const ExperimentConfig& c) {
  Json panels = Json::array();
  for (const auto& p : c.panels) {
    Json ds = Json::array(), rs = Json::array();
    for (const auto& d : p.distances) ds.push_back(to_decimal_string(d));
    for (auto r : p.rules) rs.push_back(rule_name(r));
    panels.push_back(Json{{"id", p.id}, {"title", p.title}, {"differ", p.differ}, {"distances", ds}, {"rules", rs}});
  }
  Json baselines = Json::array();
  if (c.rescaled_baseline) baselines.push_back("rescaled-linear");
  if (c.from_source_baseline) baselines.push_back("q-from-source");
  return Json{{"format", "ttql-experiment/1"},
              {"steps", c.steps},
              {"seed", c.seed},
              {"targets", c.targets},
              {"seeds", c.seeds},
              {"baselines", baselines},
              {"step_size", step_size_name(c.step_size)},
              {"q0", to_decimal_string(c.q0)},
              {"target",
               Json{{"seed", c.target.seed}, {"states", c.target.states}, {"actions", c.target.actions},
                    {"gamma", to_decimal_string(c.target.gamma)}}},
              {"panels", panels}};
}

std::string curve_csv_name(const Curve& c) {
  return "curve-" + (c.panel == "all" ? "" : c.panel + "-") + label_token(c.label) + ".csv";
}

Json experiment_results_json(const ExperimentResult& r) {
  Json curves = Json::array();
  const std::size_t N = r.config.steps;
  for (const auto& c : r.curves) {
    const TransferCounts t = total_transfers(c);
    curves.push_back(Json{{"panel", c.panel},
                          {"label", c.label},
                          {"kind", c.kind},
                          {"rule", rule_name(c.rule)},
                          {"step_size", step_size_name(c.step_size)},
                          {"differ", c.differ},
                          {"distance", to_decimal_string(c.distance)},
                          {"delta_mean", c.delta_mean()},
                          {"final_error", Json{{"mean", c.error.mean(N)}, {"lo", c.error.lo(N)}, {"hi", c.error.hi(N)}}},
                          {"transfers", t.transfers},
                          {"transfers_beta_above_1", t.beta_above_1},
                          {"transfers_beta_maybe_above_1", t.beta_maybe_above_1},
                          {"above_q_learning_from", &c == &r.curves[0] ? 0 : above_from(c, r.curves[0])},
                          {"csv", curve_csv_name(c)}});
  }
  Json results{{"format", "ttql-experiment-result/2"},
               {"config", experiment_config_json(r.config)},
               {"seeds", Json{{"targets", Json{{"first", r.config.target.seed}, {"count", r.config.targets}}},
                              {"sampling", Json{{"first", r.config.seed}, {"count", r.config.seeds}}},
                              {"note", "target t uses generator seed target.seed + t; seed k draws s' from one xoshiro256** "
                                       "stream seeded with seed + k, shared by every curve"}}},
               {"bands", Json{{"method", "Student t, two-sided 95%: mean +- t_{0.975,m-1} sd/sqrt(m)"},
                              {"units", r.config.targets > 1 ? "per-target means over the seeds" : "runs (seeds)"},
                              {"of", "the certified upper bounds on E_n"}}},
               {"curves", curves}};
  return results;
}

}  // namespace ttql
