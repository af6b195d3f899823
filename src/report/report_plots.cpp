#include "ttql/report/report_plots.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "ttql/report/report.hpp"
#include "ttql/report/report_fields.hpp"
#include "ttql/report/report_text.hpp"
#include "ttql/report/svg_plot.hpp"
#include "ttql/paper/paper_results.hpp"

namespace ttql {
namespace fs = std::filesystem;
namespace {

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
              "rows whose certificate says violated. Where some bound is ≤ 0 its ratio is drawn where it is, on a y axis that is "
              "logarithmic away from 0 and linear near it (its legend says within which ±t).";
  for (const auto& k : kinds) {
    Plot p;
    p.title = paper_result_name(k.theorem, k.form) + (std::string(k.form) == "final" ? " (final form)" : "") + ": bound ÷ actual";
    p.x_label = "n";
    p.y_label = "bound ÷ actual";
    p.x_log = p.y_log = true;
    p.reference_y = 1;
    p.reference_label = "bound = actual";
    p.highlight_label = "violated";
    std::vector<PlotSeries> series;
    for (const auto& run : runs)
      for (const auto& [file, doc] : run.documents) {
        if (doc.value("theorem", "") != k.theorem) continue;
        const Json params = doc.value("params", Json::object());
        if (params.value("form", "") != k.form || !doc.contains("rows")) continue;
        PlotSeries s;
        s.name = "c = " + params.value("gamma_beta", std::string("?")) + (runs.size() > 1 ? " (" + short_name(run) + ")" : "");
        for (const auto& r : doc.at("rows")) {
          if (!r.contains("n")) continue;  // a range row's hull is no ratio at one n: single rows only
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
  // ttql-experiment-result/2: "hi", the upper end of the mean's 95% band; /1: "error_upper".
  auto err_col = std::find(header.begin(), header.end(), "hi") - header.begin();
  if (err_col == static_cast<long>(header.size())) err_col = std::find(header.begin(), header.end(), "error_upper") - header.begin();
  if (step_col == static_cast<long>(header.size()) || err_col == static_cast<long>(header.size()))
    refuse(run, file, "line 1: expected the columns step and hi (or error_upper)");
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
  g.caption = "E_n = max |Q_n − Q*| against the step n, from the experiment's CSVs (the upper end of the 95% band of the mean of "
              "certified upper bounds on E_n over the simulated runs). A simulation, not a certificate: these files are checked only "
              "against the run's ttql-manifest.json.";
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

// A p-value bracket: "1", "[0.312, 0.313]", or below 10^-3 its upper end "≤ 3.2e-7".
std::string p_value_text(const std::string& lo, const std::string& hi) {
  const RatInterval x = interval_from_text(lo, hi);
  if (x.hi < Rational(1, 1000)) return "≤ " + display_upper_scientific(x.hi);
  return shown_number(lo, hi, 3).shown;
}

// The audit's rows with the numbers the p-values are about: m, the runs counted at n (those of
// the R runs whose hypothesis 0 <= beta_i <= 1 holds), is the binomial's number of trials.
NoteTable audit_table(const Json& doc, const std::string& title) {
  const Json params = doc.value("params", Json::object());
  const std::string runs = params.value("runs", Json("?")).dump(), delta = params.value("delta", std::string("?")),
                    alpha = params.value("alpha", std::string("?"));
  NoteTable t;
  t.caption = title + ": the rows";
  t.header = {"n", "m (runs counted, of R = " + runs + ")", "printed: k", "printed: p-value", "printed: verdict",
              "corrected: k", "corrected: p-value", "corrected: verdict"};
  for (const auto& r : doc.at("rows")) {
    std::vector<std::string> row{std::to_string(r.value("n", std::uint64_t{0})), std::to_string(r.value("hypothesis_holds", std::uint64_t{0}))};
    for (const char* bound : {"printed", "corrected"}) {
      const Json test = r.value(bound, Json::object()), p = test.value("p_value", Json::object());
      const std::uint64_t k = test.value("violations", std::uint64_t{0}), und = test.value("undecided", std::uint64_t{0});
      row.push_back(std::to_string(k) + (und ? " (+" + std::to_string(und) + " undecided)" : ""));
      row.push_back(p_value_text(p.value("lo", std::string("0")), p.value("hi", std::string("1"))));
      row.push_back(test.value("verdict", std::string("?")));
    }
    t.rows.push_back(row);
  }
  t.footnote = "m = the runs counted at n: those of the R = " + runs + " runs with 0 ≤ β_i ≤ 1 for every i < n (the theorem's "
               "hypothesis), so m ≤ R; k = those of the m whose certified E_n exceeds the bound. p-value = P(X ≥ k) for "
               "X ~ Binomial(m, δ), δ = " + delta + ": m trials, not R (a bracket where some runs are undecided). Verdicts by "
               "Holm's step-down at level α = " + alpha + " over the rows with m > 0 of each bound; 'no-runs': m = 0.";
  return t;
}

void audit_plots(const RunDirectory& run, const std::map<std::string, UnitRewards>& unit_rewards, ReportModel& m) {
  PlotGroup g;
  for (const auto& name : run.certificates)
    if (const std::string w = audit_assumption_warning(run.documents.at(name), unit_rewards);
        !w.empty() && std::find(g.warnings.begin(), g.warnings.end(), w) == g.warnings.end())
      g.warnings.push_back(w);
  g.heading = "Theorem 1 audit: violation rate against n (" + dir_label(run) + ")";
  g.caption = "For each n, the fraction of runs (among those with 0 ≤ β_i ≤ 1) whose certified E_n exceeds Theorem 1's printed "
              "bound and the corrected bound, with Clopper–Pearson intervals; the dashed line is δ. 'violated': Holm's correction "
              "at level α rejects a rate ≤ δ. An interval reaching above δ without that is not refuted, which is not verified.";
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
    // The two bounds in two colours, the corrected one's points and intervals a little to the right
    // of the printed one's (a factor 10^0.015 in n), so that neither hides the other.
    const char* bounds[2][3] = {{"printed", "printed bound (the paper's): violations / runs counted at n", "#0072b2"},
                                {"corrected", "corrected bound: violations / runs counted at n (drawn slightly right of n)", "#d55e00"}};
    for (const auto& [bound, name, color] : bounds) {
      const double shift = std::string_view(bound) == "corrected" ? std::pow(10.0, 0.015) : 1.0;
      PlotSeries points;
      points.name = name;
      points.color = color;
      points.line = false;
      points.markers = true;
      for (const auto& r : doc.at("rows")) {
        const double n = static_cast<double>(r.value("n", std::uint64_t{0})) * shift;
        const Json t = r.value(bound, Json::object());
        const std::uint64_t m_runs = r.value("hypothesis_holds", std::uint64_t{0}), k = t.value("violations", std::uint64_t{0});
        const Json rate = t.value("rate", Json::object());
        ErrorBar e{n, to_double(rate.value("lo", "0")), to_double(rate.value("hi", "1")), std::nullopt, color};
        if (m_runs) e.mid = static_cast<double>(k) / static_cast<double>(m_runs);
        p.error_bars.push_back(e);
        if (m_runs && t.value("verdict", "") == "violated") points.highlighted.push_back(points.points.size());
        if (m_runs) points.points.emplace_back(n, static_cast<double>(k) / static_cast<double>(m_runs));
      }
      p.series.push_back(points);
    }
    p.highlight_label = "violated (Holm)";
    g.svgs.push_back(render_svg(p));
    g.tables.push_back(audit_table(doc, p.title));
  }
  if (!g.svgs.empty()) m.plots.push_back(std::move(g));
}

}  // namespace

void add_report_plots(const std::vector<RunDirectory>& runs, const std::map<std::string, UnitRewards>& unit_rewards, ReportModel& m) {
  rates_plots(runs, m);
  for (const auto& run : runs) {
    if (run.kind == RunKind::experiment) figure1_plots(run, m);
    if (run.kind == RunKind::audit) audit_plots(run, unit_rewards, m);
  }
}

}  // namespace ttql
