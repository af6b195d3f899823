#include "ttql/cli.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <limits>
#include <filesystem>

#include "ttql/atomic_output.hpp"
#include "ttql/certify_pair.hpp"
#include "ttql/coq_export.hpp"
#include "ttql/json_reader.hpp"
#include "ttql/rational.hpp"
#include "ttql/rates_cli.hpp"
#include "ttql/runs_cli.hpp"
#include "ttql/rates_instances.hpp"
#include "ttql/report.hpp"
#include "ttql/sha256.hpp"

namespace ttql {

namespace {
constexpr const char* kDescription =
    "ttql-certify: certified checks of the bounds in 'Target Transfer Q-Learning and Its\n"
    "Convergence Analysis' (AAAI 2019) on a concrete pair of finite discounted MDPs.\n\n"
    "Reads PAIR.json (format ttql-mdp-pair/1, docs/input-format.md), computes the optimal\n"
    "Q-functions of both MDPs and of the auxiliary MDPs of Proposition 1's proof exactly in\n"
    "rationals or as rigorous enclosures, cross-checks them with MPFR value iteration, and\n"
    "decides every instance of qstar, delta, prop1, prop1.chain and prop1.step as holds,\n"
    "violated or undecided. One certificate per instance (docs/certificate-spec.md) and\n"
    "summary.json are written to DIR, atomically.\n\n"
    "The convergence-rate results: ttql-certify rates --help\n"
    "TTQL runs, the paper's Figure 1: ttql-certify experiment --help\n"
    "The Theorem 1 audit by simulation: ttql-certify audit --help\n";
constexpr const char* kFooter =
    "\nExit codes:\n"
    "  0  every instance decided (a violation is a finding, not an error)\n"
    "  2  usage error or rejected input; nothing is written\n"
    "  3  some instance undecided\n"
    "  5  internal inconsistency (two methods disagreed): a bug, please report\n";
}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  if (argc > 1 && std::string(argv[1]) == "rates") return run_rates_cli(argc - 1, argv + 1, out, err);
  if (argc > 1 && std::string(argv[1]) == "experiment") return run_experiment_cli(argc - 1, argv + 1, out, err);
  if (argc > 1 && std::string(argv[1]) == "audit") return run_audit_cli(argc - 1, argv + 1, out, err);
  CLI::App app{kDescription, "ttql-certify"};
  app.footer(kFooter);
  std::string input, out_dir, mode = "auto", witness = "auto", vi_width_text = "1/1000000";
  bool json = false, normalize = false, quiet = false;
  unsigned precision = 113;
  std::uint64_t vi_budget = CertifyOptions{}.vi_budget;
  std::size_t max_mib = 256;
  std::string betas_text, rates_n = "1..100,1000,10000,100000,1000000";
  bool no_rates = false, coq = false;
  app.add_option("PAIR.json", input, "the MDP pair to certify")->required();
  app.add_option("--out", out_dir, "output directory (default: certs/<name>/)");
  app.add_option("--mode", mode, "auto: exact for <= 100 states, else enclose; exact; enclose")
      ->check(CLI::IsMember({"auto", "exact", "enclose"}));
  app.add_option("--witness", witness,
                 "exact mode's witness: auto (exact Q* while its text is under 64 KiB, else rounded); "
                 "exact; rounded (20-digit Q* with an exact residual bound: small certificates)")
      ->check(CLI::IsMember({"auto", "exact", "rounded"}));
  app.add_option("--precision", precision, "bits of the MPFR reference value iteration (default 113, IEEE quad precision, on MPFR's two-limb fast path)")
      ->check(CLI::Range(32u, 100000u));
  app.add_option("--vi-width", vi_width_text,
                 "certified width at which the reference value iteration stops, an exact rational "
                 "(default 1/1000000)");
  app.add_option("--vi-budget", vi_budget,
                 "iterations the reference value iteration may take (default 100000); an MDP whose stopping "
                 "rule needs more is not compared, and summary.json lists it under skipped")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000000000}));
  app.add_option("--beta", betas_text, "extra beta* values (comma list of rationals) for the rates results");
  app.add_option("--rates-n", rates_n, "n grid of the rates results (default 1..100 and powers of ten to 10^6)");
  app.add_flag("--no-rates", no_rates, "skip the rates results (Theorems 1-3, Corollary)");
  app.add_flag("--normalize", normalize, "rescale each transition row exactly to sum 1 (recorded in certificates)");
  app.add_flag("--coq", coq, "also write a Coq proof script (.v) beside each certificate that has one, and "
                           "coq-report.txt listing what has none (docs/coq.md)");
  app.add_flag("--json", json, "print summary.json on stdout instead of the table");
  app.add_flag("-q,--quiet", quiet, "no progress lines on stderr");
  app.add_option("--max-input-mib", max_mib, "reject input files larger than this (default 256)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{65536}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help
      out << app.help();
      return kExitDecided;
    }
    err << "ttql-certify: " << e.what() << "\n(run ttql-certify --help)\n";
    return kExitBadInput;
  }

  CertifyOptions options;
  options.mode = mode == "exact" ? SolveMode::exact : mode == "enclose" ? SolveMode::enclose : SolveMode::automatic;
  options.vi_precision = precision;
  options.vi_budget = vi_budget;
  options.exact_witness_max_chars = witness == "exact"     ? std::numeric_limits<std::size_t>::max()
                                    : witness == "rounded" ? 0
                                                           : kExactWitnessMaxChars;
  std::string why;
  auto width = parse_rational(vi_width_text, why);
  if (!width || *width <= 0) {
    err << "ttql-certify: --vi-width must be a positive exact rational" << (why.empty() ? "" : ": " + why) << "\n";
    return kExitBadInput;
  }
  options.vi_width = *width;
  options.rates = !no_rates;
  options.rates_n = rates_n;
  options.coq = coq;
  try {
    parse_n_range(rates_n);
    if (!betas_text.empty()) options.extra_betas = parse_nonnegative_rationals(betas_text, "--beta");
  } catch (const std::invalid_argument& e) {
    err << "ttql-certify: " << e.what() << "\n";
    return kExitBadInput;
  }

  MdpPair pair;
  std::string sha;
  const auto started = std::chrono::steady_clock::now();
  auto elapsed_ms = [&] {
    return static_cast<long>(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
  };
  try {
    const std::string bytes = read_file_limited(input, max_mib << 20);
    sha = sha256_hex(bytes);
    ParseOptions po;
    po.normalize = normalize;
    po.default_name = std::filesystem::path(input).stem().string();
    pair = parse_mdp_pair(read_json_strict(bytes), po);
    if (!quiet)
      err << "ttql-certify: read " << pair.source.states << " states x " << pair.source.actions << " actions in "
          << elapsed_ms() << " ms\n";
  } catch (const InputError& e) {
    err << "ttql-certify: " << input << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    PairResult result = certify_pair(pair, sha, options, quiet ? nullptr : &err);
    const std::string coq_line = coq ? add_coq_report(result.files, result.coq_notes) : std::string();
    const std::filesystem::path dir = out_dir.empty() ? std::filesystem::path("certs") / pair.name : std::filesystem::path(out_dir);
    write_directory_atomically(dir, result.files);
    if (!quiet) err << "ttql-certify: wrote " << result.files.size() << " files; " << elapsed_ms() << " ms in all\n";
    if (json) out << dump_document(result.summary);
    else {
      print_table(out, result.instances);
      print_rate_runs(out, result.rate_labels, result.rate_runs);
      out << "certificates: " << dir.string() << "/\n" << coq_line;
    }
    for (const auto& in : result.instances)
      if (in.verdict == Verdict::undecided) return kExitUndecided;
    for (const auto& runs : result.rate_runs)
      for (const auto& run : runs)
        if (run.verdict == Verdict::undecided) return kExitUndecided;
    return kExitDecided;
  } catch (const ConsistencyError& e) {
    err << "ttql-certify: INTERNAL INCONSISTENCY: " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::invalid_argument& e) {
    err << "ttql-certify: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "ttql-certify: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace ttql
