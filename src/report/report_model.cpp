#include "ttql/report/report_model.hpp"

#include "ttql/core/rational.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "ttql/core/input_error.hpp"
#include "ttql/report/report.hpp"
#include "ttql/report/report_text.hpp"
#include "ttql/report/report_explain.hpp"
#include "ttql/report/report_fields.hpp"
#include "ttql/report/report_plots.hpp"
#include "ttql/paper/paper_results.hpp"

namespace ttql {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kLinksPerNote = 6;

struct Collected {
  std::map<PaperResult, std::vector<ReportItem>> stated, corrected, info;
  std::map<PaperResult, std::vector<std::string>> warnings;  // failing assumptions, in order, each once
  void warn(PaperResult r, const std::string& w) {
    auto& list = warnings[r];
    if (!w.empty() && std::find(list.begin(), list.end(), w) == list.end()) list.push_back(w);
  }
};

void add_tally(VerdictTally& t, const std::string& v) {
  if (v == "holds") ++t.holds;
  else if (v == "violated") ++t.violated;
  else if (v == "undecided") ++t.undecided;
}

void collect_pair(const RunDirectory& run, std::size_t index, Collected& c) {
  const Json& rows = field(run, "summary.json", run.documents.at("summary.json"), "instances");
  for (const auto& r : rows) {
    ReportItem it{index, text_field(run, "summary.json", r, "file"), text_field(run, "summary.json", r, "verdict"), 0, "", Json::object()};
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
    ReportItem it{index, file, text_field(run, file, r, "verdict"), 0, "", Json::object()};
    it.series = series;
    it.params = params;
    if (th == "lemma2") {
      const std::string part = r.value("part", "");
      it.series = "(a, b) = (" + r.value("a", Json()).dump() + ", " + r.value("b", Json()).dump() + ")";
      (part == "conclusion" ? c.stated : c.info)[PaperResult::lemma2].push_back(it);
      continue;
    }
    const bool range = r.contains("n_from");  // a range row: every n from n_from to n_to
    it.n = field(run, file, r, range ? "n_from" : "n").get<std::uint64_t>();
    it.n_last = range ? field(run, file, r, "n_to").get<std::uint64_t>() : it.n;
    if (th == "thm3" && form == "middle") {
      c.stated[PaperResult::thm3_middle].push_back(it);
      if (it.n_last >= 3) {  // the corrected statement is about n >= 3
        ReportItem from3 = it;
        from3.n = std::max<std::uint64_t>(it.n, 3);
        c.corrected[PaperResult::thm3_middle].push_back(from3);
      }
    } else if (th == "thm3") c.stated[PaperResult::thm3_final].push_back(it);
    else if (th == "thm2" && form == "intermediate") c.stated[PaperResult::thm2_sumw2].push_back(it);
    else if (th == "thm2") c.stated[PaperResult::thm2].push_back(it);
    else if (th == "corollary") c.info[PaperResult::corollary1].push_back(it);
    else if (th == "thm1") {  // the printed bound's right-hand side, or the corrected bound's: labelled apart
      it.series = (form == "corrected" ? "corrected bound (range " + params.value("range", std::string("?")) + ", |S||A| = " +
                                             params.value("pairs", Json(0)).dump() + "), "
                                       : std::string("printed bound, ")) + it.series;
      c.info[PaperResult::thm1].push_back(it);
    }
  }
}

// An audit of a pair outside Theorem 1's assumptions (rewards outside [0, 1]) is listed with the
// warning, and its rows are not counted for or against the theorem.
void collect_audit(const RunDirectory& run, std::size_t index, const std::string& file, const Json& doc,
                   const std::map<std::string, UnitRewards>& unit_rewards, Collected& c) {
  const std::string warning = audit_assumption_warning(doc, unit_rewards);
  c.warn(PaperResult::thm1, warning);
  const Json params = doc.value("params", Json::object());
  const std::string setting = doc.value("input", Json::object()).value("name", std::string("?")) + ", " +
                              params.value("rule", std::string("?")) + ", Q_0 = " + params.value("q0", std::string("?"));
  // The printed bound is the statement; the corrected one (docs/experiments.md) is listed beside
  // it, with verdicts (supported, not-refuted) that never count as "holds".
  for (const auto& r : field(run, file, doc, "rows"))
    for (const std::string bound : {"printed", "corrected"}) {
      const Json& test = field(run, file, r, bound.c_str());
      ReportItem it{index, file, text_field(run, file, test, "verdict"), 0, "", Json::object()};
      it.n = it.n_last = field(run, file, r, "n").get<std::uint64_t>();
      it.series = setting + ", " + bound + " bound" + (warning.empty() ? "" : " (rewards outside [0, 1]: not counted)");
      (bound == "printed" && warning.empty() ? c.stated : c.info)[PaperResult::thm1].push_back(it);
    }
}

bool is_rates_theorem(const std::string& t) {
  return t == "thm1" || t == "thm2" || t == "thm3" || t == "corollary" || t == "lemma2";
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
  std::vector<InstanceNote> notes(const std::vector<ReportItem>& items, const std::string& what) const {
    std::vector<InstanceNote> out;
    std::map<std::pair<std::size_t, std::string>, std::vector<const ReportItem*>> groups;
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
        for (const ReportItem* i : g) add_tally(t, i->verdict);
        note.text = where + ": " + (g.front()->series.empty() ? "" : g.front()->series + ": ") + std::to_string(t.holds) + " of " +
                    std::to_string(g.size()) + " " + what + " hold" + (t.violated ? ", " + std::to_string(t.violated) + " violated" : "") +
                    (t.undecided ? ", " + std::to_string(t.undecided) + " undecided" : "");
        for (const ReportItem* i : g) {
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

  std::vector<Link> certificate_links(const std::vector<ReportItem>& items) const {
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

std::vector<Link> coq_links(PaperResult r, const ReportContext& ctx) {
  std::vector<Link> out;
  const std::string base = ctx.coq_file.empty() ? "" : relative_href(ctx.coq_file, ctx.report_dir);
  for (const auto& t : coq_theorems())
    if (t.result == r) out.push_back({std::string(t.name) + " (" + t.role + ")", base.empty() ? "" : base + "#" + t.name, t.meaning});
  return out;
}

}  // namespace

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

  // The rewards of every pair: the --mdp files', and each pair run's own summary.json.
  std::map<std::string, UnitRewards> unit_rewards = ctx.unit_rewards;
  for (const auto& run : runs)
    if (run.kind == RunKind::pair)
      if (const auto r = summary_unit_rewards(run.documents.at("summary.json"))) unit_rewards[run.pair_sha256] = *r;
  Collected c;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunDirectory& run = runs[i];
    VerificationRow v{dir_label(run), run_kind_name(run.kind), "", "", "", true, {}, {}};
    switch (run.kind) {
      case RunKind::pair:
        v.subject = "pair " + run.pair_name + " (input SHA-256 " + run.pair_sha256.substr(0, 12) + "…)";
        collect_pair(run, i, c);
        for (auto [key, list] : {std::pair{"evaluated", &v.evaluated}, {"not_evaluated", &v.not_evaluated}})
          for (const auto& text : field(run, "summary.json", field(run, "summary.json", run.documents.at("summary.json"), "coverage"), key))
            list->push_back(text.is_string() ? text.get<std::string>() : text.dump());
        break;
      case RunKind::rates: v.subject = "convergence-rate results"; break;
      case RunKind::audit: v.subject = std::to_string(run.certificates.size()) + " Theorem 1 audit certificate(s)"; break;
      case RunKind::experiment: v.subject = "Figure 1 runs"; break;
    }
    if (run.kind == RunKind::pair || run.kind == RunKind::rates)
      for (const auto& [file, doc] : run.documents)
        if (file != "summary.json" && is_rates_theorem(doc.value("theorem", ""))) collect_rates_certificate(run, i, file, doc, c);
    if (run.kind == RunKind::audit)
      for (const auto& file : run.certificates) collect_audit(run, i, file, run.documents.at(file), unit_rewards, c);
    const bool has_thm1 = std::any_of(run.documents.begin(), run.documents.end(),
                                      [](const auto& d) { return d.second.value("theorem", "") == "thm1"; });
    if (run.kind == RunKind::pair && has_thm1)
      if (const auto r = summary_unit_rewards(run.documents.at("summary.json"))) {
        const std::string w = thm1_assumption_warning(run.pair_name, *r);
        c.warn(PaperResult::thm1, w.empty() ? w : w + "; its Theorem 1 rows are the bound's right-hand side, values only.");
      }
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
    row.why = explain_result(r, row.status, c.stated[r]);
    const std::string what = r == PaperResult::qstar ? "certificates" : r == PaperResult::lemma2 ? "conclusions" : "instances";
    row.instances = b.notes(c.stated[r], what);
    auto more = b.notes(c.info[r], r == PaperResult::prop1 ? "chains of the proof" : r == PaperResult::lemma2 ? "hypotheses a < b" : "rows");
    row.instances.insert(row.instances.end(), more.begin(), more.end());
    std::vector<ReportItem> all = c.stated[r];
    all.insert(all.end(), c.info[r].begin(), c.info[r].end());
    row.certificates = b.certificate_links(all);
    row.coq = coq_links(r, ctx);
    row.warnings = c.warnings[r];
    if (row.status == ResultStatus::holds)
      for (const auto& t : coq_theorems())
        if (t.result == r && std::string_view(t.role) == "refutes" && row.refuted_by.empty()) row.refuted_by = t.name;
    m.results.push_back(std::move(row));
  }

  for (const auto& run : runs)
    if (run.kind == RunKind::pair) m.pairs.push_back(pair_section(run, ctx));
  add_report_plots(runs, unit_rewards, m);
  return m;
}

}  // namespace ttql
