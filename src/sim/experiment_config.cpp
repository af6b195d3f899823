// An experiment's configuration: the defaults (the paper's Figure 1), the JSON it is read
// from (every rule names its JSON pointer) and the JSON it is recorded as.
#include <cstdint>
#include <stdexcept>

#include "ttql/core/rational.hpp"
#include "ttql/sim/experiment.hpp"

namespace ttql {
namespace {

Rational q(const char* text) {
  std::string why;
  return *parse_rational(text, why);
}

std::vector<Rational> qs(std::initializer_list<const char*> texts) {
  std::vector<Rational> v;
  for (const char* t : texts) v.push_back(q(t));
  return v;
}

std::uint64_t read_count(const JsonValue& v, const std::string& ptr, std::uint64_t lo, std::uint64_t hi) {
  const Rational x = read_rational(v, ptr);
  if (denominator(x) != 1 || x < lo || x > hi)
    throw InputError(ptr, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return numerator(x).convert_to<unsigned long>();
}

std::string read_string(const JsonValue& v, const std::string& ptr) {
  require_kind(v, JsonValue::Kind::string, ptr);
  return v.text;
}

}  // namespace

std::vector<TargetRule> all_transfer_rules() {
  return {TargetRule::no_safe, TargetRule::mnbe_safe, TargetRule::oracle_safe, TargetRule::sampled_mnbe_safe};
}

ExperimentConfig default_experiment_config() {
  ExperimentConfig c;
  c.target.seed = 1;
  c.target.gamma = q("0.9");
  const std::vector<TargetRule> all = all_transfer_rules();
  c.panels = {
      {"a", "sources M11-M13 differ from M0 in gamma", "gamma", qs({"0.01", "0.03", "0.1"}), all},
      {"b", "sources M21-M23 differ from M0 in r", "r", qs({"0.01", "0.05", "0.2"}), all},
      {"c", "sources M31-M33 differ from M0 in P", "P", qs({"0.1", "0.3", "0.6"}), all},
      {"d", "source M4 (all components, d = 0.02)", "all", qs({"0.02"}), all},
      {"e", "source M5 (all components, d = 0.1)", "all", qs({"0.1"}), all},
      {"f", "source M6 (all components, d = 0.3)", "all", qs({"0.3"}), all},
  };
  return c;
}

ExperimentConfig parse_experiment_config(const JsonValue& doc) {
  check_keys(doc, "", {"format", "steps", "seed", "step_size", "q0", "target", "panels", "targets", "seeds", "baselines"},
             {"format", "panels"});
  if (doc.find("format")->kind != JsonValue::Kind::string || doc.find("format")->text != "ttql-experiment/1")
    throw InputError("/format", "expected \"ttql-experiment/1\"");
  ExperimentConfig c = default_experiment_config();
  c.panels.clear();
  if (auto* v = doc.find("steps")) c.steps = read_count(*v, "/steps", 1, 10000000);
  if (auto* v = doc.find("seed")) c.seed = read_count(*v, "/seed", 0, UINT64_MAX);
  if (auto* v = doc.find("step_size")) {
    try {
      c.step_size = parse_step_size(read_string(*v, "/step_size"));
    } catch (const std::invalid_argument& e) {
      throw InputError("/step_size", e.what());
    }
  }
  if (auto* v = doc.find("q0")) c.q0 = read_rational(*v, "/q0");
  if (auto* v = doc.find("targets")) c.targets = read_count(*v, "/targets", 1, kMaxTargetsOrSeeds);
  if (auto* v = doc.find("seeds")) c.seeds = read_count(*v, "/seeds", 1, kMaxTargetsOrSeeds);
  if (auto* bs = doc.find("baselines")) {
    require_kind(*bs, JsonValue::Kind::array, "/baselines");
    c.rescaled_baseline = c.from_source_baseline = false;
    for (std::size_t k = 0; k < bs->items.size(); ++k) {
      const std::string bp = pointer_append("/baselines", k);
      const std::string text = read_string(bs->items[k], bp);
      if (text == "rescaled-linear") c.rescaled_baseline = true;
      else if (text == "q-from-source") c.from_source_baseline = true;
      else throw InputError(bp, "expected \"rescaled-linear\" or \"q-from-source\"");
    }
  }
  if (auto* t = doc.find("target")) {
    check_keys(*t, "/target", {"seed", "states", "actions", "gamma"}, {});
    if (auto* v = t->find("seed")) c.target.seed = read_count(*v, "/target/seed", 0, UINT64_MAX);
    if (auto* v = t->find("states")) c.target.states = read_count(*v, "/target/states", 1, 2000);
    if (auto* v = t->find("actions")) c.target.actions = read_count(*v, "/target/actions", 1, 1000);
    if (auto* v = t->find("gamma")) {
      c.target.gamma = read_rational(*v, "/target/gamma");
      if (c.target.gamma < 0 || c.target.gamma >= 1) throw InputError("/target/gamma", "gamma must be in [0, 1)");
    }
  }
  const JsonValue& panels = *doc.find("panels");
  require_kind(panels, JsonValue::Kind::array, "/panels");
  if (panels.items.empty() || panels.items.size() > 26) throw InputError("/panels", "expected 1 to 26 panels");
  for (std::size_t i = 0; i < panels.items.size(); ++i) {
    const std::string p = pointer_append("/panels", i);
    const JsonValue& pv = panels.items[i];
    check_keys(pv, p, {"id", "title", "differ", "distances", "rules"}, {"id", "differ", "distances"});
    PanelConfig panel;
    panel.id = read_string(*pv.find("id"), p + "/id");
    if (panel.id.empty() || panel.id.size() > 16 ||
        panel.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789") != std::string::npos)
      throw InputError(p + "/id", "expected 1 to 16 lower-case letters or digits (it names files)");
    for (const auto& other : c.panels)
      if (other.id == panel.id) throw InputError(p + "/id", "duplicate panel id \"" + panel.id + "\"");
    if (auto* v = pv.find("title")) panel.title = read_string(*v, p + "/title");
    panel.differ = read_string(*pv.find("differ"), p + "/differ");
    if (panel.differ != "gamma" && panel.differ != "r" && panel.differ != "P" && panel.differ != "all")
      throw InputError(p + "/differ", "expected gamma, r, P or all");
    const JsonValue& ds = *pv.find("distances");
    require_kind(ds, JsonValue::Kind::array, p + "/distances");
    if (ds.items.empty() || ds.items.size() > 8) throw InputError(p + "/distances", "expected 1 to 8 distances");
    for (std::size_t k = 0; k < ds.items.size(); ++k) {
      const Rational d = read_rational(ds.items[k], pointer_append(p + "/distances", k));
      if (d < 0 || d > 1) throw InputError(pointer_append(p + "/distances", k), "a distance must be in [0, 1]");
      panel.distances.push_back(d);
    }
    panel.rules = all_transfer_rules();
    if (auto* rs = pv.find("rules")) {
      require_kind(*rs, JsonValue::Kind::array, p + "/rules");
      panel.rules.clear();
      for (std::size_t k = 0; k < rs->items.size(); ++k) {
        const std::string rp = pointer_append(p + "/rules", k);
        TargetRule rule;
        try {
          rule = parse_rule(read_string(rs->items[k], rp));
        } catch (const std::invalid_argument& e) {
          throw InputError(rp, e.what());
        }
        if (rule == TargetRule::q_learning) throw InputError(rp, "q-learning is run for every panel; name a transfer rule");
        for (TargetRule other : panel.rules)
          if (other == rule) throw InputError(rp, std::string("duplicate rule ") + rule_name(rule));
        panel.rules.push_back(rule);
      }
      if (panel.rules.empty()) throw InputError(p + "/rules", "expected at least one rule");
    }
    c.panels.push_back(std::move(panel));
  }
  return c;
}

}  // namespace ttql
