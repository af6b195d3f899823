#include "ttql/io/report_model.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "ttql/core/input_error.hpp"
#include "ttql/io/report.hpp"
#include "ttql/io/report_text.hpp"
#include "ttql/io/svg_plot.hpp"
#include "ttql/results/paper_results.hpp"

namespace ttql {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kLinksPerNote = 6;
constexpr std::size_t kMaxShownEntries = 400;  // Q* tables up to 20 x 20 are shown in full

[[noreturn]] void refuse(const RunDirectory& run, const std::string& file, const std::string& why) {
  throw UsageError((run.path / file).string() + ": " + why);
}

const Json& field(const RunDirectory& run, const std::string& file, const Json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) refuse(run, file, std::string("missing field ") + key);
  return j.at(key);
}
std::string text_field(const RunDirectory& run, const std::string& file, const Json& j, const char* key) {
  const Json& v = field(run, file, j, key);
  if (!v.is_string()) refuse(run, file, std::string("field ") + key + " is not a string");
  return v.get<std::string>();
}

double to_double(const std::string& rational) {
  try {
    return mpq_class(rational, 10).get_d();
  } catch (const std::exception&) {
    return NAN;
  }
}
double mid(const Json& enclosure) {
  return (to_double(enclosure.value("lo", "")) + to_double(enclosure.value("hi", ""))) / 2;
}

// One decided instance, or one row of a rates or audit certificate.
struct Item {
  std::size_t run;
  std::string file;       // certificate file
  std::string verdict;    // holds, violated, undecided (audits: violated, consistent, undecided, no-runs)
  std::uint64_t n = 0;    // rates and audit rows
  std::string series;     // rates: "c = 3/5", audits: the setting; "" for pair instances
  Json params;
};

struct Collected {
  std::map<PaperResult, std::vector<Item>> stated, corrected, info;
};

std::string dir_label(const RunDirectory& run) { return run.path.lexically_normal().generic_string(); }
// The directory's own name ("hand-pair" for certs/hand-pair/), for legends.
std::string short_name(const RunDirectory& run) {
  fs::path p = run.path.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

void add_tally(VerdictTally& t, const std::string& v) {
  if (v == "holds") ++t.holds;
  else if (v == "violated") ++t.violated;
  else if (v == "undecided") ++t.undecided;
}

void collect_pair(const RunDirectory& run, std::size_t index, Collected& c) {
  const Json& rows = field(run, "summary.json", run.documents.at("summary.json"), "instances");
  for (const auto& r : rows) {
    Item it{index, text_field(run, "summary.json", r, "file"), text_field(run, "summary.json", r, "verdict"), 0, "", Json::object()};
    it.params = r.value("params", Json::object());
    const std::string th = text_field(run, "summary.json", r, "theorem");
    const std::string norm = it.params.value("norm", "");
    if (th == "qstar" || th == "delta") c.stated[PaperResult::qstar].push_back(it);
    else if (th == "prop1") c.stated[PaperResult::prop1].push_back(it);
    else if (th == "prop1.chain") {
      c.info[PaperResult::prop1].push_back(it);
      if (norm == "induced") c.corrected[PaperResult::prop1].push_back(it);
    } else if (th == "prop1.step") {
      c.stated[PaperResult::prop1_steps].push_back(it);
      if (norm != "entrywise") c.corrected[PaperResult::prop1_steps].push_back(it);
    }
  }
}

void collect_rates_certificate(const RunDirectory& run, std::size_t index, const std::string& file, const Json& doc, Collected& c) {
  const std::string th = doc.value("theorem", "");
  const Json params = doc.value("params", Json::object());
  const std::string form = params.value("form", "");
  const std::string series = "c = " + params.value("gamma_beta", std::string("?"));
  for (const auto& r : field(run, file, doc, "rows")) {
    Item it{index, file, text_field(run, file, r, "verdict"), 0, "", Json::object()};
    it.series = series;
    it.params = params;
    if (th == "lemma2") {
      const std::string part = r.value("part", "");
      it.series = "(a, b) = (" + r.value("a", Json()).dump() + ", " + r.value("b", Json()).dump() + ")";
      (part == "conclusion" ? c.stated : c.info)[PaperResult::lemma2].push_back(it);
      continue;
    }
    it.n = field(run, file, r, "n").get<std::uint64_t>();
    if (th == "thm3" && form == "middle") {
      c.stated[PaperResult::thm3_middle].push_back(it);
      if (it.n >= 3) c.corrected[PaperResult::thm3_middle].push_back(it);
    } else if (th == "thm3") c.stated[PaperResult::thm3_final].push_back(it);
    else if (th == "thm2" && form == "intermediate") c.stated[PaperResult::thm2_sumw2].push_back(it);
    else if (th == "thm2") c.stated[PaperResult::thm2].push_back(it);
    else if (th == "corollary") c.info[PaperResult::corollary1].push_back(it);
    else if (th == "thm1") c.info[PaperResult::thm1].push_back(it);
  }
}

void collect_audit(const RunDirectory& run, std::size_t index, const std::string& file, const Json& doc, Collected& c) {
  const Json params = doc.value("params", Json::object());
  const std::string setting = doc.value("input", Json::object()).value("name", std::string("?")) + ", " +
                              params.value("rule", std::string("?")) + ", Q_0 = " + params.value("q0", std::string("?"));
  for (const auto& r : field(run, file, doc, "rows")) {
    Item it{index, file, text_field(run, file, r, "verdict"), 0, "", Json::object()};
    it.n = field(run, file, r, "n").get<std::uint64_t>();
    it.series = setting;
    c.stated[PaperResult::thm1].push_back(it);
  }
}

bool is_rates_theorem(const std::string& t) {
  return t == "thm1" || t == "thm2" || t == "thm3" || t == "corollary" || t == "lemma2";
}

// "violated at n = 1, 2; holds at n = 3..100, 10^3 (99 points)" for the rows of one series.
std::string series_summary(const std::vector<const Item*>& rows) {
  std::map<std::string, std::vector<std::uint64_t>> by;
  for (const Item* r : rows) by[r->verdict].push_back(r->n);
  std::string out;
  for (const char* v : {"violated", "undecided", "holds", "consistent", "no-runs", "value"}) {
    auto it = by.find(v);
    if (it == by.end()) continue;
    std::sort(it->second.begin(), it->second.end());
    out += (out.empty() ? "" : "; ") + std::string(v == std::string("value") ? "values" : v) + " at n = " + display_n_points(it->second);
  }
  return out;
}

struct Builder {
  const std::vector<RunDirectory>& runs;
  const ReportContext& ctx;

  Link cert_link(std::size_t run, const std::string& file) const {
    std::string text = file;
    if (text.ends_with(".json")) text.resize(text.size() - 5);
    return {text, relative_href(runs[run].path / file, ctx.report_dir), ""};
  }

  // Notes for the items of one result: one per run (pair instances) or per series (rates, audits).
  std::vector<InstanceNote> notes(const std::vector<Item>& items, const std::string& what) const {
    std::vector<InstanceNote> out;
    std::map<std::pair<std::size_t, std::string>, std::vector<const Item*>> groups;
    std::vector<std::pair<std::size_t, std::string>> order;
    for (const auto& it : items) {
      auto key = std::pair{it.run, it.series.empty() ? std::string() : it.file + "|" + it.series};
      if (!groups.count(key)) order.push_back(key);
      groups[key].push_back(&it);
    }
    for (const auto& key : order) {
      const auto& g = groups[key];
      InstanceNote note;
      const std::string where = short_name(runs[key.first]);
      if (g.front()->series.empty() || g.front()->n == 0) {
        VerdictTally t;
        for (const Item* i : g) add_tally(t, i->verdict);
        note.text = where + ": " + (g.front()->series.empty() ? "" : g.front()->series + ": ") + std::to_string(t.holds) + " of " +
                    std::to_string(g.size()) + " " + what + " hold" + (t.violated ? ", " + std::to_string(t.violated) + " violated" : "") +
                    (t.undecided ? ", " + std::to_string(t.undecided) + " undecided" : "");
        for (const Item* i : g) {
          if (i->verdict != "violated" && i->verdict != "undecided") continue;
          if (note.links.size() < kLinksPerNote) note.links.push_back(cert_link(i->run, i->file));
          else ++note.more;
        }
        std::set<std::string> seen;  // lemma2: many rows, one file
        std::vector<Link> unique;
        for (auto& l : note.links)
          if (seen.insert(l.text).second) unique.push_back(l);
        note.links = unique;
      } else {
        note.text = where + ", " + g.front()->series + ": " + series_summary(g);  // the file is in the certificates column
      }
      out.push_back(note);
    }
    return out;
  }

  std::vector<Link> certificate_links(const std::vector<Item>& items) const {
    std::vector<Link> out;
    std::set<std::size_t> pair_runs;
    std::set<std::string> files;
    for (const auto& it : items) {
      if (it.series.empty()) {
        pair_runs.insert(it.run);
      } else if (files.insert(std::to_string(it.run) + "/" + it.file).second) {
        out.push_back(cert_link(it.run, it.file));
      }
    }
    for (std::size_t r : pair_runs)
      out.insert(out.begin(), Link{short_name(runs[r]) + "/summary.json", relative_href(runs[r].path / "summary.json", ctx.report_dir), ""});
    return out;
  }
};

// Why the status is what it is, from the pattern of the failures where the project knows it.
std::string explain(PaperResult r, ResultStatus s, const std::vector<Item>& stated) {
  std::set<std::string> violated_norms, violated_c;
  std::uint64_t max_violated_n = 0;
  for (const auto& i : stated)
    if (i.verdict == "violated") {
      violated_norms.insert(i.params.value("norm", ""));
      violated_c.insert(i.params.value("gamma_beta", ""));
      max_violated_n = std::max(max_violated_n, i.n);
    }
  if (s == ResultStatus::no_instances) return "No certificate about it in the given directories.";
  if (s == ResultStatus::undecided)
    return "No instance is violated, but some are undecided: their enclosures overlap. Rerun with --mode exact (pairs) or a higher --precision (rates).";
  switch (r) {
    case PaperResult::qstar:
      return "Each Q* is certified (an exact fixed point of the Bellman optimality operator, or a rounding with an exact residual "
             "bound) and cross-checked with MPFR value iteration; Δ is enclosed from the two.";
    case PaperResult::prop1:
      if (s == ResultStatus::holds) return "Δ is at most the right-hand side for every (γ′, γ″, r′, r″) ∈ Ω and both readings of ‖P1 − P2‖.";
      if (violated_norms == std::set<std::string>{"entrywise"})
        return std::string("Violated only with ‖P1 − P2‖ read entrywise (max over s, a, s′), a reading the proof's P step does not "
                           "support. ") + (s == ResultStatus::corrected ? "With the induced (row-sum) norm every chain of the proof holds: the corrected statement." : "");
      return std::string("As stated, for all of Ω, it is false: the proof changes r, P and γ one at a time and supports only the "
                         "combination (γ′, γ″, r′, r″) that matches the order it uses. ") +
             (s == ResultStatus::corrected ? "Δ ≤ the sum along each of the six orders (induced norm) holds at every instance: the corrected statement."
                                           : "The corrected statement (the chain along each order, induced norm) does not hold at every instance here either.");
    case PaperResult::prop1_steps:
      if (s == ResultStatus::holds) return "Each one-component bound the proof cites holds on every edge of the cube of auxiliary MDPs.";
      if (s == ResultStatus::corrected) return "The P step fails with ‖P1 − P2‖ read entrywise; with the induced (row-sum) norm, the one the bound needs, every step holds.";
      return "A one-component bound fails even with the induced norm.";
    case PaperResult::thm1:
      if (s == ResultStatus::fails)
        return "Audited by simulation: the violation rate's Clopper–Pearson interval lies above δ. The proof applies Lemma 1 without its "
               "factor (b − a)² (x(s′) ranges over [0, γ/(1−γ)]) and takes the max over (s, a) before the Hoeffding step, which needs "
               "a union bound over the |S||A| pairs.";
      return "A statement about probabilities: the certificates give its right-hand side (values, not claims), and a simulation audit "
             "can only find evidence against it.";
    case PaperResult::lemma1:
      return "A probability inequality (Hoeffding's, for a < x_i < b): there is nothing to evaluate on an MDP. Theorem 1's proof applies "
             "it without the factor (b − a)².";
    case PaperResult::thm2:
      if (s == ResultStatus::holds) return "Σ w_k² ≤ the printed bound at every certified (c, n).";
      if (violated_c == std::set<std::string>{"1/2"})
        return "The c = 1/2 branch fails: it is the proof's bound (sumw2) with Σ 1/t ≤ 1 + ln n, and step (d) of the proof is false "
               "for k = n − 1. The branch c ≠ 1/2 holds at every certified instance.";
      return "Violated at the instances listed.";
    case PaperResult::thm2_sumw2:
      if (s == ResultStatus::holds) return "The proof's intermediate bound holds at every certified (c, n).";
      if (max_violated_n <= 3)
        return "Step (d) replaces 1/(n−k) + ln(n−1) − ln(n−k) (Lemma 2) by ln(n−2) − ln(n−k) + 1, which is false for k = n − 1; "
               "from n = 4 on the slack in the other terms hides it.";
      return "Violated at the instances listed.";
    case PaperResult::corollary1:
      return "Orders of growth as n → ∞: no finite computation decides them. The explicit constants behind each O(·), from the printed "
             "Theorem 2, are certified on the n listed.";
    case PaperResult::lemma2:
      if (s == ResultStatus::holds) return "Σ_{i=a}^{b} 1/i ≤ 1/a + ln b − ln a at every certified (a, b).";
      return "Violated at the instances listed.";
    case PaperResult::thm3_middle:
      if (s == ResultStatus::holds) return "α_n ≤ the middle form at every certified (c, n).";
      if (max_violated_n <= 2)
        return "False at n = 1 and 2 for c > 0: the proof pulls out the factor (1 + c) of i = 1, which α_1 does not have, and bounds "
               "the empty sum Σ_{i=2}^{n−1} (Lemma 2 with a > b) by c(0.5 − ln 2) < 0. " +
               std::string(s == ResultStatus::corrected ? "From n = 3 on it holds at every certified n." : "");
      return "Violated at the instances listed.";
    case PaperResult::thm3_final:
      if (s == ResultStatus::holds) return "C¹/n^{1−c} ≥ (n−1)^c/n · C¹ absorbs the middle form's failures at small n.";
      return "Violated at the instances listed.";
    case PaperResult::thm4:
      return "Orders of growth as n → ∞, combining Theorems 1–3: no finite computation decides them. The safe condition's test rests "
             "on MNE(Q) ≤ MNBE(Q)/(1 − γ).";
  }
  return "";
}

std::vector<Link> coq_links(PaperResult r, const ReportContext& ctx) {
  std::vector<Link> out;
  const std::string base = ctx.coq_file.empty() ? "" : relative_href(ctx.coq_file, ctx.report_dir);
  for (const auto& t : coq_theorems())
    if (t.result == r) out.push_back({std::string(t.name) + " (" + t.role + ")", base.empty() ? "" : base + "#" + t.name, t.meaning});
  return out;
}

// ----- Q* and Delta of a pair -----

PairSection pair_section(const RunDirectory& run, const ReportContext& ctx) {
  PairSection p;
  p.heading = "Pair " + run.pair_name + " (" + dir_label(run) + ")";
  p.sha256 = run.pair_sha256;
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

// ----- plots -----

void rates_plots(const std::vector<RunDirectory>& runs, ReportModel& m) {
  struct Kind {
    const char* theorem;
    const char* form;
  };
  const Kind kinds[] = {{"thm3", "middle"}, {"thm3", "final"}, {"thm2", "printed"}, {"thm2", "intermediate"}, {"corollary", "constant"}};
  PlotGroup g;
  g.heading = "Bound ÷ actual against n, per rates series";
  g.caption = "Each line is one certificate: the right-hand side divided by the left-hand side (midpoints of their enclosures, "
              "in double precision: a picture, not a proof). Below the dashed line at 1 the bound is violated; red rings mark the "
              "rows whose certificate says violated.";
  for (const auto& k : kinds) {
    Plot p;
    p.title = paper_result_name(k.theorem, k.form) + (std::string(k.form) == "final" ? " (final form)" : "") + ": bound ÷ actual";
    p.x_label = "n";
    p.y_label = "bound ÷ actual";
    p.x_log = p.y_log = true;
    p.reference_y = 1;
    p.reference_label = "bound = actual";
    p.highlight_label = "violated";
    p.floor_label = "bound 0 (bottom edge)";
    std::vector<PlotSeries> series;
    for (const auto& run : runs)
      for (const auto& [file, doc] : run.documents) {
        if (doc.value("theorem", "") != k.theorem) continue;
        const Json params = doc.value("params", Json::object());
        if (params.value("form", "") != k.form || !doc.contains("rows")) continue;
        PlotSeries s;
        s.name = "c = " + params.value("gamma_beta", std::string("?")) + (runs.size() > 1 ? " (" + short_name(run) + ")" : "");
        for (const auto& r : doc.at("rows")) {
          const double lhs = mid(r.value("lhs", Json::object())), rhs = mid(r.value("rhs", Json::object()));
          if (!(lhs > 0) || !std::isfinite(rhs)) continue;
          if (r.value("verdict", "") == "violated") s.highlighted.push_back(s.points.size());
          s.points.emplace_back(static_cast<double>(r.value("n", std::uint64_t{0})), rhs / lhs);
        }
        if (!s.points.empty()) series.push_back(std::move(s));
      }
    if (series.empty()) continue;
    for (std::size_t i = 0; i < series.size(); ++i) series[i].color = series_color(i, series.size());
    p.series = std::move(series);
    g.svgs.push_back(render_svg(p));
  }
  if (!g.svgs.empty()) m.plots.push_back(std::move(g));
}

std::vector<std::pair<double, double>> csv_curve(const RunDirectory& run, const std::string& file) {
  std::istringstream in(run.files.at(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string cell;
    while (std::getline(h, cell, ',')) header.push_back(cell);
  }
  const auto step_col = std::find(header.begin(), header.end(), "step") - header.begin();
  const auto err_col = std::find(header.begin(), header.end(), "error_upper") - header.begin();
  if (step_col == static_cast<long>(header.size()) || err_col == static_cast<long>(header.size()))
    refuse(run, file, "line 1: expected the columns step and error_upper");
  std::vector<std::pair<double, double>> all;
  for (std::size_t lineno = 2; std::getline(in, line); ++lineno) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    char* end = nullptr;
    const auto number = [&](long col) {
      if (col >= static_cast<long>(cells.size())) refuse(run, file, "line " + std::to_string(lineno) + ": too few columns");
      const double v = std::strtod(cells[col].c_str(), &end);
      if (cells[col].empty() || *end) refuse(run, file, "line " + std::to_string(lineno) + ": not a number: " + cells[col]);
      return v;
    };
    all.emplace_back(number(step_col), number(err_col));
  }
  // Steps 1..20 and about 200 log-spaced ones: enough for a log-log picture.
  std::vector<std::pair<double, double>> out;
  double next = 1;
  for (const auto& pt : all) {
    if (pt.first < 1) continue;
    if (pt.first <= 20 || pt.first >= next || &pt == &all.back()) {
      out.push_back(pt);
      next = std::max(next, pt.first) * std::pow(10.0, 0.02);
    }
  }
  return out;
}

void figure1_plots(const RunDirectory& run, ReportModel& m) {
  const Json& doc = run.documents.at("results.json");
  PlotGroup g;
  g.heading = "Figure 1 (" + dir_label(run) + ")";
  g.caption = "E_n = max |Q_n − Q*| against the step n, from the experiment's CSVs (certified upper bounds on E_n of the simulated "
              "runs). A simulation, not a certificate: these files are checked only against the run's ttql-manifest.json.";
  const Json panels = doc.value("config", Json::object()).value("panels", Json::array());
  std::vector<Json> curves(doc.at("curves").begin(), doc.at("curves").end());
  for (const auto& panel : panels) {
    const std::string id = panel.value("id", "");
    Plot p;
    p.title = "(" + id + ") " + panel.value("title", "");
    p.x_label = "step n";
    p.y_label = "E_n (upper bound)";
    p.x_log = p.y_log = true;
    for (const auto& c : curves) {
      const std::string cp = c.value("panel", "");
      if (cp != id && cp != "all") continue;
      PlotSeries s;
      s.name = c.value("label", "");
      s.points = csv_curve(run, c.value("csv", ""));
      s.dashed = cp == "all";
      p.series.push_back(std::move(s));
    }
    for (std::size_t i = 0; i < p.series.size(); ++i) p.series[i].color = p.series[i].dashed ? "#000000" : series_color(i, p.series.size());
    if (!p.series.empty()) g.svgs.push_back(render_svg(p));
  }
  if (!g.svgs.empty()) m.plots.push_back(std::move(g));
}

void audit_plots(const RunDirectory& run, ReportModel& m) {
  PlotGroup g;
  g.heading = "Theorem 1 audit: violation rate against n (" + dir_label(run) + ")";
  g.caption = "For each n, the fraction of runs (among those with 0 ≤ β_i ≤ 1) whose certified E_n exceeds Theorem 1's bound, with "
              "its Clopper–Pearson interval; the dashed line is δ. 'violated' means the interval lies above δ.";
  for (const auto& name : run.certificates) {
    const Json& doc = run.documents.at(name);
    const Json params = doc.value("params", Json::object());
    Plot p;
    p.title = doc.value("input", Json::object()).value("name", std::string("?")) + ": " + params.value("rule", std::string("?")) +
              ", Q_0 = " + params.value("q0", std::string("?"));
    p.x_label = "n";
    p.y_label = "violation rate";
    p.x_log = true;
    p.y_domain = std::pair{0.0, 1.0};
    p.width = 580;
    p.height = 280;
    p.reference_y = to_double(params.value("delta", std::string("0")));
    p.reference_label = "δ = " + params.value("delta", std::string("?"));
    PlotSeries points;
    points.name = "violations / runs counted";
    points.color = "#0072b2";
    points.line = false;
    points.markers = true;
    for (const auto& r : doc.at("rows")) {
      const double n = static_cast<double>(r.value("n", std::uint64_t{0}));
      const std::uint64_t m_runs = r.value("hypothesis_holds", std::uint64_t{0}), k = r.value("violations", std::uint64_t{0});
      const Json rate = r.value("rate", Json::object());
      ErrorBar e{n, to_double(rate.value("lo", "0")), to_double(rate.value("hi", "1")), std::nullopt};
      if (m_runs) e.mid = static_cast<double>(k) / static_cast<double>(m_runs);
      p.error_bars.push_back(e);
      if (m_runs && r.value("verdict", "") == "violated") points.highlighted.push_back(points.points.size());
      if (m_runs) points.points.emplace_back(n, static_cast<double>(k) / static_cast<double>(m_runs));
    }
    p.highlight_label = "violated";
    p.series.push_back(points);
    g.svgs.push_back(render_svg(p));
  }
  if (!g.svgs.empty()) m.plots.push_back(std::move(g));
}

}  // namespace

std::string relative_href(const fs::path& target, const fs::path& from_dir) {
  const fs::path rel = fs::weakly_canonical(fs::absolute(target)).lexically_relative(fs::weakly_canonical(fs::absolute(from_dir)));
  std::string out;
  for (unsigned char c : rel.generic_string()) {
    if (std::isalnum(c) || std::string_view("-._~/").find(static_cast<char>(c)) != std::string_view::npos) out += static_cast<char>(c);
    else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

ShownNumber shown_number(const std::string& lo, const std::string& hi, int digits) {
  const RatInterval x = interval_from_text(lo, hi);
  return {display_outward(x, digits), exact_text(x), display_is_exact(x, digits)};
}

ReportModel build_report(const std::vector<RunDirectory>& runs, const std::vector<CheckOutcome>& checks, const ReportContext& ctx) {
  ReportModel m;
  std::vector<std::string> names;
  for (const auto& r : runs)
    if (r.kind == RunKind::pair) names.push_back(r.pair_name);
  m.title = "Target Transfer Q-Learning (AAAI 2019): certified results" + (names.empty() ? std::string() : " for " + [&] {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  }());
  if (!ctx.coq_file.empty()) m.coq_file = relative_href(ctx.coq_file, ctx.report_dir);

  Collected c;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunDirectory& run = runs[i];
    VerificationRow v{dir_label(run), run_kind_name(run.kind), "", "", "", true};
    switch (run.kind) {
      case RunKind::pair:
        v.subject = "pair " + run.pair_name + " (input SHA-256 " + run.pair_sha256.substr(0, 12) + "…)";
        collect_pair(run, i, c);
        break;
      case RunKind::rates: v.subject = "convergence-rate results"; break;
      case RunKind::audit: v.subject = std::to_string(run.certificates.size()) + " Theorem 1 audit certificate(s)"; break;
      case RunKind::experiment: v.subject = "Figure 1 runs"; break;
    }
    if (run.kind == RunKind::pair || run.kind == RunKind::rates)
      for (const auto& [file, doc] : run.documents)
        if (file != "summary.json" && is_rates_theorem(doc.value("theorem", ""))) collect_rates_certificate(run, i, file, doc, c);
    if (run.kind == RunKind::audit)
      for (const auto& file : run.certificates) collect_audit(run, i, file, run.documents.at(file), c);
    if (run.kind == RunKind::experiment) {
      v.verified = false;
      v.verdict = "no certificates (a simulation): its files match the run's ttql-manifest.json";
    } else {
      v.verdict = "verified: ttql-check verified all " + std::to_string(checks.at(i).verified) + " files";
      v.command = checks.at(i).command;
    }
    m.verification.push_back(v);
  }

  const Builder b{runs, ctx};
  for (PaperResult r : paper_results_in_order()) {
    ResultRow row;
    row.result = r;
    row.heading = paper_result_heading(r);
    row.statement = paper_result_statement(r);
    StatusEvidence e;
    e.decidable = !(r == PaperResult::thm1 || r == PaperResult::lemma1 || r == PaperResult::corollary1 || r == PaperResult::thm4);
    for (const auto& it : c.stated[r]) add_tally(e.stated, it.verdict);
    if (c.corrected.count(r)) {
      e.corrected = VerdictTally{};
      for (const auto& it : c.corrected[r]) add_tally(*e.corrected, it.verdict);
    }
    row.status = classify_result(e);
    row.why = explain(r, row.status, c.stated[r]);
    const std::string what = r == PaperResult::qstar ? "certificates" : r == PaperResult::lemma2 ? "conclusions" : "instances";
    row.instances = b.notes(c.stated[r], what);
    auto more = b.notes(c.info[r], r == PaperResult::prop1 ? "chains of the proof" : r == PaperResult::lemma2 ? "hypotheses a < b" : "rows");
    row.instances.insert(row.instances.end(), more.begin(), more.end());
    std::vector<Item> all = c.stated[r];
    all.insert(all.end(), c.info[r].begin(), c.info[r].end());
    row.certificates = b.certificate_links(all);
    row.coq = coq_links(r, ctx);
    m.results.push_back(std::move(row));
  }

  for (const auto& run : runs)
    if (run.kind == RunKind::pair) m.pairs.push_back(pair_section(run, ctx));
  rates_plots(runs, m);
  for (const auto& run : runs) {
    if (run.kind == RunKind::experiment) figure1_plots(run, m);
    if (run.kind == RunKind::audit) audit_plots(run, m);
  }
  return m;
}

}  // namespace ttql
