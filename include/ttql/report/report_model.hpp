// The content of the reviewer's report, independent of its format (HTML or Markdown): the
// verification of each directory, the table of the paper's results, Q* and Delta of each
// pair, and the plots.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ttql/report/checker_run.hpp"
#include "ttql/report/paper_index.hpp"
#include "ttql/report/report_input.hpp"

namespace ttql {

struct Link {
  std::string text, href;  // href: a relative path (percent-encoded), or "" for plain text
  std::string title;       // shown on hover (HTML) or after the link (Markdown); may be empty
};

// A number as the report shows it: decimals rounded outward, and the exact value.
struct ShownNumber {
  std::string shown, exact;
  bool is_exact = false;  // shown == exact value
};

struct InstanceNote {
  std::string text;         // e.g. "certs/hand-pair: 32 of 32 hold"
  std::vector<Link> links;  // the instances worth opening (violated, undecided), the first few
  std::size_t more = 0;     // how many more there are than links
};

struct ResultRow {
  PaperResult result;
  std::string heading, statement, why;
  ResultStatus status = ResultStatus::no_instances;
  std::vector<InstanceNote> instances;
  std::vector<Link> certificates;
  std::vector<Link> coq;  // text = theorem name (+ role), href = Paper.v#name or ""
  // The Coq theorem that refutes the statement in general, where the status is "holds" (so
  // only on these instances): the page says "holds on these instances; false in general".
  std::string refuted_by;
  // The status as the page prints it, refuted_by included.
  std::string status_text() const;
  // The paper's assumptions that fail for instances of this result (rewards outside [0, 1] for
  // Theorem 1), one sentence each naming the pair: shown beside the result.
  std::vector<std::string> warnings;
};

struct QStarTable {
  std::string mdp;  // "source" or "target"
  std::size_t states = 0, actions = 0;
  std::string gamma, method;
  std::vector<std::vector<ShownNumber>> q;  // [s][a]; empty when too large to show
  std::vector<long> policy;
  Link certificate;
};

struct PairSection {
  std::string heading;  // "Pair hand-pair (certs/hand-pair)"
  std::string sha256;
  std::vector<QStarTable> qstar;
  ShownNumber delta;
  long argmax_state = 0, argmax_action = 0;
  Link delta_certificate;
  // With --normalize: what it rescaled (summary.json's normalization), as a sentence; else "".
  std::string normalization;
  // The paper's assumptions that fail for this pair and the results they affect, or "".
  std::string assumption_warning;
};

struct VerificationRow {
  std::string directory, kind, subject, verdict, command;
  bool verified = false;  // false only for experiments, which have no certificates
  std::vector<std::string> evaluated, not_evaluated;  // a pair run's summary.json coverage
};

// A small table shown with a group of plots (an audit's rows), its cells plain text.
struct NoteTable {
  std::string caption, footnote;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct PlotGroup {
  std::string heading, caption;
  std::vector<std::string> warnings;  // failing assumptions of what is plotted, shown above the plots
  std::vector<std::string> svgs;
  std::vector<NoteTable> tables;      // shown after the plots
};

struct ReportModel {
  std::string title;
  std::vector<VerificationRow> verification;
  std::vector<ResultRow> results;
  std::vector<PairSection> pairs;
  std::vector<PlotGroup> plots;
  std::string coq_file;  // link to proofs/Paper.v relative to the report, or "" when not found
};

// Whether each MDP of a pair has every reward in [0, 1], the paper's standing assumption.
struct UnitRewards {
  bool source = true, target = true;
};

struct ReportContext {
  std::filesystem::path report_dir;  // where the report is written: links are relative to it
  std::filesystem::path coq_file;    // proofs/Paper.v of the project, or empty when unknown
  // The pair files' rewards, by their SHA-256 (from the --mdp files): an audit's certificate
  // names its pair by SHA-256 only. A pair run's own summary.json `assumptions` says it too.
  std::map<std::string, UnitRewards> unit_rewards;
};

// Builds the report from the runs (in command-line order) and their checks (one per run;
// ignored for experiments). Throws UsageError naming the file when a certificate or CSV lacks
// a field the report reads.
ReportModel build_report(const std::vector<RunDirectory>& runs, const std::vector<CheckOutcome>& checks, const ReportContext& context);

// A path relative to `from_dir`, percent-encoded for use as a link ("../certs/hand-pair/delta.json").
std::string relative_href(const std::filesystem::path& target, const std::filesystem::path& from_dir);

// The exact rational text shown as decimals rounded outward (report_text.hpp); an exact value
// that is no short decimal but a fraction of at most kShownFractionChars characters is shown as
// "P/Q ∈ [lo, hi]" (is_exact: the page shows the exact value itself).
inline constexpr std::size_t kShownFractionChars = 24;
ShownNumber shown_number(const std::string& lo, const std::string& hi, int digits = 6);

}  // namespace ttql
