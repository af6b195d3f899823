#include "ttql/report/report_fields.hpp"
#include "ttql/report/report_plots.hpp"

namespace ttql {
namespace {
constexpr std::size_t kMaxShownEntries = 400;  // Q* tables up to 20 x 20 are shown in full
}  // namespace

std::optional<UnitRewards> summary_unit_rewards(const Json& summary) {
  const Json a = summary.value("assumptions", Json::object()).value("rewards_in_unit_interval", Json());
  if (!a.is_object() || !a.value("source", Json()).is_boolean() || !a.value("target", Json()).is_boolean()) return std::nullopt;
  return UnitRewards{a.at("source").get<bool>(), a.at("target").get<bool>()};
}

std::string thm1_assumption_warning(const std::string& pair, const UnitRewards& r, bool source_used) {
  const bool source_out = source_used && !r.source;
  if (!source_out && r.target) return "";
  const std::string where = source_out && !r.target ? "source and target" : source_out ? "source" : "target";
  return "Assumption fails: pair " + pair + " has rewards outside [0, 1] (in its " + where +
         "), the paper's standing assumption, used by Theorem 1's Hoeffding step: Theorem 1 does not cover this pair";
}

std::string audit_assumption_warning(const Json& doc, const std::map<std::string, UnitRewards>& unit_rewards) {
  const Json input = doc.value("input", Json::object());
  const auto it = unit_rewards.find(input.value("sha256", std::string()));
  if (it == unit_rewards.end()) return "";
  const bool source_used = doc.value("params", Json::object()).value("rule", std::string()) != "q-learning";
  const std::string w = thm1_assumption_warning(input.value("name", std::string("?")), it->second, source_used);
  return w.empty() ? w : w + ", so its audit rows (" + input.value("name", std::string("?")) + ", rule " +
                             doc.value("params", Json::object()).value("rule", std::string("?")) +
                             ") are shown but not counted for or against the theorem.";
}

PairSection pair_section(const RunDirectory& run, const ReportContext& ctx) {
  PairSection p;
  p.heading = "Pair " + run.pair_name + " (" + dir_label(run) + ")";
  p.sha256 = run.pair_sha256;
  if (const auto nz = run.documents.at("summary.json").find("normalization"); nz != run.documents.at("summary.json").end())
    p.normalization = "The certified MDPs are the file's rows rescaled by --normalize: rows rescaled " +
                      std::to_string(nz->value("rows_rescaled", std::uint64_t{0})) + ", the largest |sum − 1| " +
                      nz->value("largest_deviation", std::string("?")) + " (tolerance " + nz->value("tolerance", std::string("?")) + ").";
  if (const auto r = summary_unit_rewards(run.documents.at("summary.json")))
    if (const std::string w = thm1_assumption_warning(run.pair_name, *r); !w.empty())
      p.assumption_warning = w + "; Q*, Δ and Proposition 1 do not rest on it.";
  for (const char* role : {"source", "target"}) {
    std::string file;
    for (const auto& r : run.documents.at("summary.json").at("instances"))
      if (r.value("theorem", "") == "qstar" && r.value("params", Json::object()).value("mdp", "") == role) file = r.value("file", "");
    if (file.empty() || !run.documents.count(file)) refuse(run, "summary.json", std::string("no qstar certificate of the ") + role);
    const Json& doc = run.documents.at(file);
    QStarTable t;
    t.mdp = role;
    t.states = field(run, file, doc, "states").get<std::size_t>();
    t.actions = field(run, file, doc, "actions").get<std::size_t>();
    t.gamma = text_field(run, file, doc, "gamma");
    t.method = text_field(run, file, doc, "method");
    for (const auto& a : field(run, file, doc, "policy")) t.policy.push_back(a.get<long>());
    if (t.states * t.actions <= kMaxShownEntries)
      for (const auto& row : field(run, file, doc, "q")) {
        std::vector<ShownNumber> cells;
        for (const auto& e : row) cells.push_back(shown_number(text_field(run, file, e, "lo"), text_field(run, file, e, "hi")));
        t.q.push_back(cells);
      }
    t.certificate = {file, relative_href(run.path / file, ctx.report_dir), ""};
    p.qstar.push_back(t);
  }
  if (!run.documents.count("delta.json")) refuse(run, "delta.json", "missing");
  const Json& d = run.documents.at("delta.json");
  const Json& lhs = field(run, "delta.json", d, "lhs");
  p.delta = shown_number(text_field(run, "delta.json", lhs, "lo"), text_field(run, "delta.json", lhs, "hi"));
  const Json& am = field(run, "delta.json", d, "argmax");
  p.argmax_state = am.at(0).get<long>();
  p.argmax_action = am.at(1).get<long>();
  p.delta_certificate = {"delta.json", relative_href(run.path / "delta.json", ctx.report_dir), ""};
  return p;
}

}  // namespace ttql
