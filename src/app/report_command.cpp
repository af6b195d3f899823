#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include "ttql/app/command_line.hpp"
#include "ttql/core/excerpt.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/report/checker_run.hpp"
#include "ttql/report/pdf_print.hpp"
#include "ttql/output/output_file.hpp"
#include "ttql/report/report_model.hpp"
#include "ttql/report/report_render.hpp"

namespace ttql {
namespace fs = std::filesystem;
namespace {

constexpr const char* kDescription =
    "\nOne page a reviewer reads, from the output directories of ttql-certify\n"
    "PAIR.json, rates, audit and experiment runs (any number, in any order): the paper's results in\n"
    "its own numbering with a status each (holds, fails, corrected, not decidable numerically), the\n"
    "instances and certificates behind it and the Coq theorem that proves or refutes it; Q*, the\n"
    "policies and Delta of each pair; plots of bound / actual for the rates, Figure 1 and the\n"
    "Theorem 1 audit. A self-contained HTML page (inline SVG, no script, no network), Markdown, or\n"
    "PDF (--out FILE.pdf: the HTML page printed by headless Chromium, which must be installed).\n\n"
    "Verified means: before anything is written, the independent checker ttql-check (next to\n"
    "ttql-certify, or --checker) re-checks a private copy of every certificate the report reads,\n"
    "the very bytes the report then shows. A directory it does not verify is refused (exit 2) and\n"
    "nothing is written. Pair and audit runs need their pair files (--mdp, matched by SHA-256;\n"
    "audits are re-simulated, ttql-check --rerun). Experiment\n"
    "runs have no certificates: they are shown as simulations, their files checked against the\n"
    "run's ttql-manifest.json only. docs/report.md describes the page.\n";
constexpr const char* kFooter =
    "\nExit codes:\n"
    "  0  the report was written\n"
    "  2  usage error, a directory that is not a ttql-certify run, a certificate ttql-check does\n"
    "     not verify, an unusable --out, or a PDF without a working Chromium; nothing is written\n"
    "  5  internal inconsistency: a bug, please report\n";

// The project's proofs/Paper.v: --proofs DIR, else proofs/ in the current directory or above it.
fs::path find_coq_file(const std::string& proofs_dir) {
  if (!proofs_dir.empty()) {
    if (!fs::is_directory(proofs_dir)) throw UsageError("--proofs " + proofs_dir + ": not a directory");
    return fs::absolute(proofs_dir) / "Paper.v";
  }
  for (fs::path d = fs::current_path(); !d.empty(); d = d.parent_path()) {
    if (fs::exists(d / "proofs" / "_CoqProject")) return d / "proofs" / "Paper.v";
    if (d == d.root_path()) break;
  }
  return {};
}

bool inside(const fs::path& file, const fs::path& dir) {
  std::error_code ec, ed;
  const fs::path f = fs::weakly_canonical(fs::absolute(file), ec), d = fs::weakly_canonical(fs::absolute(dir), ed);
  if (ec || ed) return false;  // a path that cannot be resolved is refused by check_output_file or the reader
  const auto rel = f.lexically_relative(d);
  return !rel.empty() && *rel.begin() != "..";
}

// Whether each MDP of the pair file `path` has its rewards in [0, 1]. Only the rewards are looked
// at, so rows that do not sum to 1 are rescaled here (the checker has verified the run against
// this very file, as the producer read it).
UnitRewards pair_unit_rewards(const std::string& path) {
  try {
    ParseOptions options;
    options.normalize = true;
    options.normalize_tolerance = Rational(std::numeric_limits<std::uint64_t>::max());
    const MdpPair pair = read_mdp_pair(read_file_limited(path, std::size_t{256} << 20), options);
    return {rewards_in_unit_interval(pair.source), rewards_in_unit_interval(pair.target)};
  } catch (const InputError& e) {
    throw UsageError("--mdp " + excerpt(path) + ": " + std::string(e.what()));
  }
}

struct ReportArgs {
  std::vector<std::string> dirs, mdps;
  OutputOptions output{.out = "-"};
  std::string format, checker_path, proofs_dir, chromium_path;
};

int write_report(ReportArgs& a, std::ostream& out, std::ostream& err) {
  auto& [dirs, mdps, options, format, checker_path, proofs_dir, chromium_path] = a;
  const std::string& out_file = options.out;
  const bool force = options.force;
  // The format follows --out's extension unless --format says it; a name that contradicts
  // --format (r.md with --format html) is refused. PDF is the HTML page printed by Chromium,
  // which must be found before any work.
  std::string ext = fs::path(out_file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool md_name = ext == ".md", html_name = ext == ".html" || ext == ".htm", pdf_name = ext == ".pdf";
  if (format.empty()) format = md_name ? "md" : pdf_name ? "pdf" : "html";
  if ((format != "md" && md_name) || (format != "html" && html_name) || (format != "pdf" && pdf_name))
    throw UsageError("--out " + excerpt(out_file) + " names " + (md_name ? "Markdown" : html_name ? "HTML" : "PDF") +
                     ", but --format is " + format);
  const std::optional<fs::path> chromium = format == "pdf" ? std::optional(find_chromium(chromium_path)) : std::nullopt;
  const bool to_stdout = out_file == "-";
  FileOutputRequest output{out_file, force, "ttql-certify report", {}, kReportMark};
  if (!to_stdout) {
    for (const auto& d : dirs) output.inputs.add_directory_entries(d);
    for (const auto& m : mdps) output.inputs.add(m);
    if (!checker_path.empty()) output.inputs.add(checker_path);
    output.inputs.add("/proc/self/exe");
    const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();  // where find_checker looks
    output.inputs.add((bin / "ttql-check").string()), output.inputs.add((bin / "checker" / "ttql-check").string());
    check_output_file(output);  // before any work: a link, a device or an input is refused here
    for (const auto& d : dirs)
      if (inside(out_file, d))
        throw UsageError("--out " + excerpt(out_file) + " is inside " + excerpt(d) +
                         ", a directory the report reads: write it elsewhere");
  }
  for (const auto& d : dirs)
    if (d == "-") throw UsageError("DIR '-': a run directory cannot be standard input: name the directory");
  for (const auto& m : mdps)
    if (m == "-")
      throw UsageError("--mdp -: ttql-check reads the pair file by its name, so it cannot be standard input: name the file");
  std::map<fs::path, std::string> mdp_sha;
  for (const auto& m : mdps) {
    try {
      mdp_sha[m] = sha256_hex(read_file_limited(m, std::size_t{256} << 20));
    } catch (const InputError& e) {
      throw UsageError("--mdp " + excerpt(m) + ": " + std::string(e.what()));
    }
  }
  std::vector<RunDirectory> runs;
  for (const auto& d : dirs) runs.push_back(read_run_directory(d));
  const fs::path self = fs::read_symlink("/proc/self/exe");
  std::optional<fs::path> checker;
  std::vector<CheckOutcome> checks;
  for (const auto& run : runs) {
    if (run.kind == RunKind::experiment) {
      checks.emplace_back();
      continue;
    }
    if (!checker) checker = find_checker(checker_path, self);
    // The pair files the checker needs: a pair run's own, and each audit's.
    std::vector<std::pair<std::string, std::string>> needed;  // (name, sha256)
    if (run.kind == RunKind::pair) needed.emplace_back(run.pair_name, run.pair_sha256);
    if (run.kind == RunKind::audit)
      for (const auto& file : run.certificates) {
        const Json input = run.documents.at(file).value("input", Json::object());
        needed.emplace_back(input.value("name", std::string("?")), input.value("sha256", std::string()));
      }
    std::vector<fs::path> pair_files;
    for (const auto& [name, sha] : needed) {
      const auto mdp = pair_file_for(sha, mdp_sha);
      if (!mdp)
        throw UsageError(excerpt(run.path.string()) + " holds certificates of the pair '" + excerpt(name) + "' (input SHA-256 " + sha +
                         "): ttql-check needs that pair file to verify them, and " +
                         (mdp_sha.empty() ? std::string("no --mdp was given: pass --mdp PAIR.json")
                                          : "no --mdp file given has that SHA-256 (" + std::to_string(mdp_sha.size()) +
                                                " given): pass the pair file the run certified"));
      if (std::find(pair_files.begin(), pair_files.end(), *mdp) == pair_files.end()) pair_files.push_back(*mdp);
    }
    checks.push_back(verify_run(*checker, run, pair_files));
  }
  ReportContext ctx;
  // An audit's certificate names its pair by SHA-256 only: its rewards come from the pair file.
  for (const auto& run : runs)
    if (run.kind == RunKind::audit)
      for (const auto& file : run.certificates) {
        const std::string sha = run.documents.at(file).value("input", Json::object()).value("sha256", std::string());
        if (const auto mdp = pair_file_for(sha, mdp_sha); mdp && !ctx.unit_rewards.count(sha))
          ctx.unit_rewards[sha] = pair_unit_rewards(mdp->string());
      }
  ctx.report_dir = to_stdout ? fs::current_path() : fs::absolute(out_file).parent_path();
  ctx.coq_file = find_coq_file(proofs_dir);
  const ReportModel model = build_report(runs, checks, ctx);
  std::string text = format == "md" ? render_report_markdown(model) : render_report_html(model);
  if (chromium) text = print_pdf(*chromium, text, ctx.report_dir, kReportMark);
  if (to_stdout) out << stamp_self_hash(text, kReportMark);
  else {
    write_output_file(output, text);
    err << "ttql-certify report: wrote " << out_file << " (" << runs.size() << " director" << (runs.size() == 1 ? "y" : "ies")
        << ", every certificate verified by ttql-check)\n";
  }
  return kExitDecided;
}

}  // namespace

Command add_report_command(CLI::App& root, std::ostream& out, std::ostream& err) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* app = root.add_subcommand("report", "one verified page a reviewer reads (HTML, Markdown or PDF) from run directories");
  app->footer(std::string(kDescription) + kFooter);
  app->add_option("DIR", a->dirs, "output directories of ttql-certify runs (pair, rates, audit, experiment)")->required();
  // One value per --mdp, so that `--mdp PAIR.json DIR` leaves DIR to the positionals.
  app->add_option("--mdp", a->mdps, "the pair file of a pair or audit run (repeatable; matched to runs by SHA-256)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  add_output_options(*app, a->output,
                     {.out = "the report file, written atomically ('-', the default: standard output); an existing file "
                             "is replaced only if it is an earlier report (or with --force), never an input",
                      .force = "replace an existing --out file that is not an earlier report",
                      .single_file = true});
  app->add_option("--format", a->format, "html, md or pdf (default: from --out's extension, else html); pdf is the HTML page "
                                        "printed by headless Chromium")
      ->check(CLI::IsMember({"html", "md", "pdf"}));
  app->add_option("--chromium", a->chromium_path, "the Chromium that prints a PDF (default: chromium or chromium-browser on PATH)");
  app->add_option("--checker", a->checker_path, "the ttql-check to verify with (default: next to ttql-certify)");
  app->add_option("--proofs", a->proofs_dir, "the project's proofs/ directory, for links to Paper.v (default: ./proofs or above)");
  return Command{app, "ttql-certify report", [a, &out, &err] { return write_report(*a, out, err); }, {}};
}

}  // namespace ttql
