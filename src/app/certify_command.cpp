#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <limits>
#include <memory>

#include "ttql/pipeline/certify_pair.hpp"
#include "ttql/core/names.hpp"
#include "ttql/solve/exact_solver.hpp"
#include "ttql/app/command_line.hpp"
#include "ttql/coq/coq_export.hpp"
#include "ttql/mdp/input_file.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/output/output_dir.hpp"
#include "ttql/documents/pair_headline.hpp"
#include "ttql/paper/paper_results.hpp"
#include "ttql/rates/rates_instances.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/report/report.hpp"
#include "ttql/core/sha256.hpp"

namespace ttql {

namespace {
constexpr const char* kDescription =
    "ttql-certify: certified checks of the bounds in 'Target Transfer Q-Learning and Its\n"
    "Convergence Analysis' (AAAI 2019) on a concrete pair of finite discounted MDPs.\n\n"
    "Reads PAIR.json (format ttql-mdp-pair/1, docs/input-format.md; '-' reads standard input),\n"
    "computes the optimal Q-functions of both MDPs and of the auxiliary MDPs of Proposition 1's\n"
    "proof exactly in rationals or as rigorous enclosures, cross-checks them with value iteration\n"
    "(doubles, then MPFR), and decides every instance of Proposition 1 and its proof, and of Theorems 1-3\n"
    "and Corollary 1 for the pair's gamma*beta*, as holds, violated or undecided. One certificate\n"
    "per instance (docs/certificate-spec.md) and summary.json are written to DIR.\n\n"
    "DIR (default ./<name>-certs) is never emptied: ttql-certify replaces only the files it wrote\n"
    "there before (listed in DIR/ttql-manifest.json) and refuses a directory holding anything\n"
    "else unless --force is given; even then it never overwrites a file it did not write.\n\n"
    "Each subcommand below has its own --help.\n";
constexpr const char* kFooter =
    "\nExit codes:\n"
    "  0  every instance decided (a violation is a finding, not an error)\n"
    "  1  with --fail-on-violation[=pair|all]: every instance decided and some in that scope violated\n"
    "  2  usage error, rejected input or unusable output directory; nothing is written\n"
    "  3  some instance undecided\n"
    "  5  internal inconsistency (two methods disagreed): a bug, please report\n";

// The pair's default name from its file name: the characters a pair name allows.
std::string name_from_path(const std::string& input) {
  if (input == "-") return "stdin";
  std::string stem = std::filesystem::path(input).stem().string();
  for (char& c : stem)
    if (!pair_name_char(c)) c = '_';
  while (!stem.empty() && stem[0] == '.') stem.erase(0, 1);
  return stem.empty() ? "pair" : stem.substr(0, 100);
}

void print_pair_report(std::ostream& out, const PairResult& result, const std::string& mdp_gamma, unsigned rates_precision) {
  print_table(out, result.certificates);
  std::vector<RatesLine> lines;
  const bool thm1_not_covered = !result.warnings.empty();
  for (const auto& r : result.rates)
    lines.push_back(RatesLine{&r.series,
                              r.beta_origin == "1"       ? "beta* = 1"
                              : r.beta_origin == "given" ? "beta* given by --beta"
                                                         : "beta* = Delta / MNE(Q_0 = 0), rounded up",
                              r.series.theorem == "thm1" && thm1_not_covered ? " (rewards outside [0, 1]: not covered)" : ""});
  print_rates(out,
              "rates results (they depend only on c = gamma*beta*, not on the pair; gamma = the target's gamma = " +
                  mdp_gamma + "):",
              lines, rates_precision, "--rates-precision");
  for (const auto& w : result.warnings) out << "* " << w << "\n";
}
// The main job's options, bound by CLI11 and read by its action.
struct CertifyArgs {
  std::string input, mode = "auto", witness = "auto", vi_width = "1/1000000";
  OutputOptions output;  // --out "" : ./<name>-certs
  bool normalize = false;
  std::string normalize_tolerance;
  std::string fail_on_violation;  // "" (not given), "pair" or "all"
  unsigned precision = 113, rates_precision = 128;
  std::size_t max_mib = kDefaultMaxInputMiB;
  std::uint64_t vi_budget = CertifyOptions{}.vi_budget;
  std::string betas, rates_n = kDefaultRatesN;
  bool no_rates = false, coq = false;
};

CertifyOptions certify_options(const CertifyArgs& a) {
  CertifyOptions options;
  options.mode = a.mode == "exact" ? SolveMode::exact : a.mode == "enclose" ? SolveMode::enclose : SolveMode::automatic;
  options.vi_precision = a.precision;
  options.vi_budget = a.vi_budget;
  options.exact_witness_max_chars = a.witness == "exact"     ? std::numeric_limits<std::size_t>::max()
                                    : a.witness == "rounded" ? 0
                                                             : kExactWitnessMaxChars;
  std::string why;
  auto width = parse_rational(a.vi_width, why);
  if (!width || *width <= 0) throw UsageError("--vi-width must be a positive exact rational" + (why.empty() ? "" : ": " + why));
  options.vi_width = *width;
  options.rates = !a.no_rates;
  options.rates_n = a.rates_n;
  options.rates_precision = a.rates_precision;
  options.coq = a.coq;
  parse_n_range(a.rates_n);
  if (!a.betas.empty()) options.extra_betas = parse_nonnegative_rationals(a.betas, "--beta");
  return options;
}

int certify(const CertifyArgs& a, std::ostream& out, std::ostream& err) {
  if (a.input.empty()) throw UsageError("give the MDP pair to certify, PAIR.json (or '-' for standard input); see --help");
  const CertifyOptions options = certify_options(a);
  const auto started = std::chrono::steady_clock::now();
  auto elapsed_ms = [&] {
    return static_cast<long>(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
  };
  MdpPair pair;
  std::string sha;
  {
    const std::string bytes = read_pair_input(a.input, a.max_mib << 20);
    sha = sha256_hex(bytes);
    ParseOptions po;
    po.normalize = a.normalize;
    if (!a.normalize_tolerance.empty()) po.normalize_tolerance = tolerance_option(a.normalize_tolerance);
    po.default_name = name_from_path(a.input);
    pair = read_mdp_pair(bytes, po);
  }
  if (pair.normalized)  // said even with -q: the certified MDPs are not the file's rows
    err << "ttql-certify: --normalize rescaled " << pair.normalization.rows_rescaled << " of "
        << pair.source.pairs() + pair.target.pairs() << " rows; the largest |sum - 1| was "
        << rational_excerpt(pair.normalization.largest_deviation) << " (tolerance "
        << rational_excerpt(pair.normalization.tolerance) << ")\n";
  if (!a.output.quiet)
    err << "ttql-certify: read " << pair.source.states << " states x " << pair.source.actions << " actions in "
        << elapsed_ms() << " ms\n";
  // The output directory is checked before any work: a refusal costs nothing.
  OutputRequest request{a.output.out.empty() ? std::filesystem::path(pair.name + "-certs") : std::filesystem::path(a.output.out),
                        a.output.force, "ttql-certify"};
  request.inputs.add(a.input);
  request.progress = a.output.quiet ? nullptr : &err;
  check_output_directory(request);

  PairResult result = certify_pair(pair, sha, options, a.output.quiet ? nullptr : &err);
  for (const auto& w : result.warnings) err << "ttql-certify: warning: " << w << "\n";
  const std::string coq_line = a.coq ? add_coq_report(result.files, result.coq_notes) : std::string();
  if (const std::string n = removed_notice(write_output_directory(request, result.files)); !n.empty())
    err << request.program << ": " << n << "\n";
  if (!a.output.quiet) err << "ttql-certify: wrote " << result.files.size() << " files; " << elapsed_ms() << " ms in all\n";

  std::vector<RateSeries> series;
  for (const auto& r : result.rates) series.push_back(r.series);
  const std::vector<ResultTally> tallies = tally_results(result.instances, series);
  const ResultTally all = total_tally(tallies);
  if (a.output.json) {
    out << dump_document(result.summary);
  } else if (a.output.quiet) {
    out << pair_verdict_line(result.instances, series, result.summary) << "\n";
  } else {
    print_pair_report(out, result, to_rational_string(pair.target.gamma), a.rates_precision);
    out << "certificates: " << request.dir.string() << "/\n" << coq_line
        << coverage_line(result.summary.at("coverage")) << "\n"
        << pair_verdict_line(result.instances, series, result.summary) << "\n";
  }
  if (all.undecided) return kExitUndecided;
  if (!a.fail_on_violation.empty() &&
      violated_in_scope(a.fail_on_violation == "all" ? FailScope::all : FailScope::pair, result.instances, series))
    return kExitViolated;
  return kExitDecided;
}

}  // namespace

Command add_certify_command(CLI::App& app, std::ostream& out, std::ostream& err) {
  auto a = std::make_shared<CertifyArgs>();
  app.description(kDescription);
  app.footer(kFooter);
  app.add_option("PAIR.json", a->input, "the MDP pair to certify ('-': standard input)");
  add_output_options(app, a->output,
                     {.out = output_directory_help("./<name>-certs"),
                      .json = "summary.json on stdout",
                      .quiet = "stdout has the verdict line only (warnings stay on stderr)"});
  app.add_option("--mode", a->mode,
                 "auto: exact for <= " + std::to_string(kAutoExactMaxStates) +
                     " states where its predicted cost is small (docs/method.md), else enclose; exact (<= " +
                     std::to_string(kExactMaxStates) + " states, refused where predicted above about 10 minutes); enclose")
      ->check(CLI::IsMember({"auto", "exact", "enclose"}));
  app.add_option("--witness", a->witness,
                 "exact mode's witness: auto (exact Q* while its text is under 64 KiB, else rounded); "
                 "exact; rounded (20-digit Q* with an exact residual bound: small certificates)")
      ->check(CLI::IsMember({"auto", "exact", "rounded"}));
  app.add_option("--precision", a->precision,
                 "bits of the reference value iteration where doubles fall short of --vi-width (default 113, IEEE quad precision, on MPFR's two-limb fast path)")
      ->check(CLI::Range(32u, 100000u));
  app.add_option("--vi-width", a->vi_width,
                 "certified width at which the reference value iteration stops, an exact rational (default 1/1000000)");
  app.add_option("--vi-budget", a->vi_budget,
                 "iterations the reference value iteration may take (default 100000); an MDP whose stopping "
                 "rule needs more is not compared, and summary.json lists it under skipped")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000000000}));
  app.add_option("--beta", a->betas, "extra beta* values (comma list of rationals) for the rates results");
  app.add_option("--rates-n", a->rates_n, "n grid of the rates results (default 1..100 and powers of ten to 10^6)");
  app.add_option("--rates-precision", a->rates_precision, "MPFR bits of the rates results (default 128)")
      ->check(CLI::Range(53u, 100000u));
  app.add_flag("--no-rates", a->no_rates, "skip the rates results (Theorems 1-3, Corollary)");
  app.add_flag("--normalize", a->normalize,
               "rescale each transition row exactly to sum 1 where |sum - 1| is at most --normalize-tolerance "
               "(a row further off is refused); stderr and summary.json say how many rows and by how much");
  app.add_option("--normalize-tolerance", a->normalize_tolerance,
                 "the largest |sum - 1| --normalize rescales, an exact rational (default 1/1000000)")
      ->needs("--normalize");
  app.add_flag("--coq", a->coq,
               "also write a Coq proof script (.v) beside each certificate that has one, and "
               "coq-report.txt listing what has none (docs/coq.md)");
  app.add_flag("--fail-on-violation{pair}", a->fail_on_violation,
               "exit 1 when every instance is decided but some is violated (for CI jobs); =pair (the "
               "default): the pair's own instances; =all: the paper's rates results too")
      ->check(CLI::IsMember({"pair", "all"}));
  app.add_option("--max-input-mib", a->max_mib,
                 "reject input files larger than this (default " + std::to_string(kDefaultMaxInputMiB) + ")")
      ->check(CLI::Range(std::size_t{1}, std::size_t{65536}));
  // Every InputError of the main job is about the pair file.
  return Command{&app, "ttql-certify", [a, &out, &err] { return certify(*a, out, err); },
                 [a] { return a->input == "-" ? std::string("standard input") : a->input; }};
}

}  // namespace ttql
