#include "ttql/campaign/campaign_report.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "ttql/campaign/campaign_dir.hpp"
#include "ttql/campaign/campaign_summary.hpp"
#include "ttql/campaign/campaign_task_run.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/output/output_file.hpp"
#include "ttql/report/report_text.hpp"
#include "ttql/report/svg_plot.hpp"

namespace ttql {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
  try {
    return read_file_limited(p.string(), std::size_t{1} << 30);
  } catch (const InputError& e) {
    throw UsageError(p.string() + ": " + e.reason);
  }
}

// "0.5234": a summary rational rounded outward (lo down, hi up) to 4 significant digits.
std::string shown(const std::string& text, bool up) {
  std::string why;
  const auto q = parse_rational(text, why);
  if (!q) return html_escape(text);
  return to_decimal_string(up ? decimal_at_least(*q, 4) : decimal_at_most(*q, 4));
}

double plotted(const Rational& q) { return std::stod(to_decimal_string(decimal_at_least(q, 6))); }

const JsonValue& at(const JsonValue& v, const char* key) {
  const JsonValue* m = v.kind == JsonValue::Kind::object ? v.find(key) : nullptr;
  if (!m) throw UsageError(std::string("campaign-summary.json: no \"") + key + "\"");
  return *m;
}

std::string task_link(const fs::path& rel, const std::string& id) {
  return "<a href=\"" + html_escape((rel / "tasks" / id / "summary.json").generic_string()) + "\">" + html_escape(id) + "</a>";
}

std::string tightness_cell(const JsonValue& t, const fs::path& rel) {
  return "[" + shown(at(t, "lo").text, false) + ", " + shown(at(t, "hi").text, true) + "] " + task_link(rel, at(t, "task").text);
}

// One step line per differing component: how many pairs have their tightness (upper end) in each of 20 bins.
std::string histogram(const CampaignSpec& spec, const std::vector<std::optional<TaskTightness>>& tight) {
  std::map<std::string, std::vector<double>> by_component;
  double top = 0;
  for (const auto& t : spec.tasks)
    if (tight[t.index]) {
      const double v = plotted(tight[t.index]->hi);
      by_component[t.generated ? t.generated->differ : std::string("listed pairs")].push_back(v);
      top = std::max(top, v);
    }
  if (by_component.empty()) return "<p>No pair has a tightness (every right-hand side can be 0).</p>";
  const double width = (top > 0 ? top : 1) / 20;
  Plot plot;
  plot.title = "Proposition 1's tightness: Delta / min over the chain orders of rhs";
  plot.x_label = "tightness (upper end)";
  plot.y_label = "pairs";
  std::size_t i = 0;
  for (const auto& [component, values] : by_component) {
    std::vector<std::size_t> count(20, 0);
    for (double v : values) ++count[std::min<std::size_t>(19, static_cast<std::size_t>(v / width))];
    PlotSeries s{"differ " + component, series_color(i++, by_component.size()), {}};
    for (std::size_t b = 0; b < 20; ++b) {
      s.points.emplace_back(b * width, static_cast<double>(count[b]));
      s.points.emplace_back((b + 1) * width, static_cast<double>(count[b]));
    }
    plot.series.push_back(std::move(s));
  }
  return render_svg(plot);
}

}  // namespace

std::string campaign_report_html(const fs::path& dir, const fs::path& checker, const fs::path& page_dir) {
  const std::string record_before = read_bytes(dir / kCampaignJsonName), summary_before = read_bytes(dir / kCampaignSummaryName);
  const TaskExit check = run_command({checker.string(), "campaign", dir.string()}, true);
  if (check.code != 0) throw UsageError(dir.string() + " is not a verified campaign (ttql-check campaign, exit " + std::to_string(check.code) + "):\n" + check.stderr_text);
  if (read_bytes(dir / kCampaignJsonName) != record_before || read_bytes(dir / kCampaignSummaryName) != summary_before)
    throw UsageError(dir.string() + " changed while it was checked");
  const CampaignRecord record = read_campaign_record(dir);
  const JsonValue summary = read_json_strict(summary_before);
  std::error_code ec;
  const fs::path rel = fs::relative(fs::weakly_canonical(dir, ec), fs::weakly_canonical(page_dir, ec), ec);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">" << kCampaignReportMark << kSelfHashPlaceholder << "\">\n<title>campaign "
    << html_escape(record.spec.name) << "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
    << "td,th{border:1px solid #bbb;padding:3px 6px;text-align:left}pre{white-space:pre-wrap}</style></head><body>\n<h1>Campaign " << html_escape(record.spec.name)
    << "</h1>\n<p>" << record.spec.tasks.size() << " tasks in " << record.spec.cells.size() << " cells, verified by <code>"
    << html_escape(checker.filename().string() + " campaign " + dir.string()) << "</code>: " << html_escape(check.stderr_text) << "</p>\n<pre>"
    << html_escape(record.spec.text) << "</pre>\n<h2>Per cell</h2>\n<table><tr><th>cell</th><th>pairs</th><th>holds</th><th>violated</th>"
    << "<th>undecided</th><th>instances holds / violated / undecided</th><th>tightness min</th><th>median</th><th>max</th></tr>\n";
  for (const JsonValue& c : at(summary, "cells").items) {
    const JsonValue &pairs = at(c, "pairs"), &counts = at(c, "counts"), &t = at(c, "prop1_tightness");
    h << "<tr><td>" << html_escape(at(c, "cell").text) << "</td><td>" << at(c, "tasks").text << "</td><td>" << at(pairs, "holds").text
      << "</td><td>" << at(pairs, "violated").text << "</td><td>" << at(pairs, "undecided").text << "</td><td>" << at(counts, "holds").text
      << " / " << at(counts, "violated").text << " / " << at(counts, "undecided").text << "</td>";
    for (const char* k : {"min", "median", "max"})
      h << "<td>" << (t.kind == JsonValue::Kind::null ? std::string("none") : tightness_cell(at(t, k), rel)) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n<h2>Distribution</h2>\n" << histogram(record.spec, task_tightness(record.spec, dir)) << "\n<h2>Extremes</h2>\n<ul>\n";
  const JsonValue& x = at(summary, "extremes");
  for (const char* k : {"tightest", "loosest"})
    h << "<li>" << k << ": " << (at(x, k).kind == JsonValue::Kind::null ? std::string("none") : tightness_cell(at(x, k), rel)) << "</li>\n";
  for (const char* k : {"violated", "undecided"}) {
    h << "<li>" << k << " pairs (" << at(x, k).items.size() << "):";
    for (const JsonValue& id : at(x, k).items) h << " " << task_link(rel, id.text);
    h << "</li>\n";
  }
  h << "</ul>\n<p>Numbers: the summary's exact rationals, rounded outward to 4 digits. The plot is a picture of each pair's upper end.</p>\n</body></html>\n";
  return h.str();
}

}  // namespace ttql
