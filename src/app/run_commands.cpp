#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <iomanip>
#include <sstream>

#include "ttql/documents/audit_document.hpp"
#include "ttql/core/names.hpp"
#include "ttql/app/command_line.hpp"
#include "ttql/sim/experiment.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/mdp/input_file.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/output/output_dir.hpp"
#include "ttql/mdp/pair_document.hpp"
#include "ttql/mdp/random_mdp.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/rates/rates_instances.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/figures/experiment_output.hpp"
#include "ttql/documents/pair_documents.hpp"

namespace ttql {
namespace {

Rational rational_option(const std::string& text, const char* option) {
  std::string why;
  auto q = parse_rational(text, why);
  if (!q) throw std::invalid_argument(std::string(option) + " must be an exact rational" + (why.empty() ? "" : ": " + why));
  return *q;
}

// The settings search of docs/experiments.md: gamma x Q_0 x rule on coin_flip_pair(50, 50, gamma).
int run_audit_search(std::size_t runs, const OutputRequest& request, bool quiet, std::ostream& out, std::ostream& err) {
  const char* gammas[] = {"1/2", "9/10", "99/100"};
  OutputFiles files;
  std::ostringstream table;
  table << std::left << std::setw(8) << "gamma" << std::setw(8) << "Q_0" << std::setw(12) << "rule" << std::setw(26)
        << "printed: violated at n" << std::setw(13) << "max E_n/rhs" << std::setw(26) << "corrected: violated at n"
        << "max E_n/rhs\n";
  check_output_directory(request);
  {
    for (const char* g : gammas) {
      const MdpPair pair = coin_flip_pair(50, 50, rational_option(g, "gamma"));
      const std::string pair_file = pair.name + ".json", doc = pair_document(pair);
      files.emplace_back(pair_file, doc);
      for (bool q0_qstar : {false, true})
        for (TargetRule rule : {TargetRule::q_learning, TargetRule::no_safe}) {
          AuditConfig cfg;
          cfg.runs = runs;
          cfg.ns = {2, 5, 10, 100, 1000};
          cfg.rule = rule;
          cfg.q0_qstar = q0_qstar;
          const AuditResult r = run_thm1_audit(pair, sha256_hex(doc), cfg, nullptr);
          const std::string name = "thm1-audit-" + underscore_non_alnum(g) + "-" + (q0_qstar ? "qstar" : "zero") + "-" + audit_rule_name(rule) + ".json";
          const Json cert = audit_certificate_json(r, pair_file);
          files.emplace_back(name, dump_document(cert));
          std::string violated, corrected;
          double ratio = 0, corrected_ratio = 0;
          for (const auto& row : r.rows) {
            if (row.printed.verdict == "violated") violated += (violated.empty() ? "" : ",") + std::to_string(row.n);
            if (row.corrected.verdict == "violated") corrected += (corrected.empty() ? "" : ",") + std::to_string(row.n);
            ratio = std::max(ratio, row.printed.max_ratio);
            corrected_ratio = std::max(corrected_ratio, row.corrected.max_ratio);
          }
          std::ostringstream rs, cs;
          rs << std::setprecision(4) << ratio;
          cs << std::setprecision(4) << corrected_ratio;
          table << std::setw(8) << g << std::setw(8) << (q0_qstar ? "Q*" : "0") << std::setw(12) << audit_rule_name(rule)
                << std::setw(26) << (violated.empty() ? "-" : violated) << std::setw(13) << rs.str() << std::setw(26)
                << (corrected.empty() ? "-" : corrected) << cs.str() << "\n";
          if (!quiet) err << "ttql-certify audit --search: gamma " << g << ", Q_0 " << (q0_qstar ? "Q*" : "0") << ", "
                          << audit_rule_name(rule) << ": " << r.seconds << " s\n";
        }
    }
    files.emplace_back("search.txt", table.str());
    if (const std::string n = removed_notice(write_output_directory(request, files)); !n.empty())
      err << request.program << ": " << n << "\n";
  }
  if (!quiet) out << table.str();
  out << runs << " runs per setting; certificates: " << request.dir.string() << "/\n";
  return kExitDecided;
}

struct ExperimentArgs {
  std::string config_file;
  OutputOptions output{.out = "experiment"};
  std::size_t steps = 0, targets = 0, seeds = 0;
  bool no_plots = false;
};

int experiment(const ExperimentArgs& a, std::ostream& out, std::ostream& err) {
  ExperimentConfig config = default_experiment_config();
  if (!a.config_file.empty()) config = parse_experiment_config(read_json_strict(read_text_input(a.config_file, 1 << 20, "--config")));
  if (a.steps) config.steps = a.steps;
  if (a.targets) config.targets = a.targets;
  if (a.seeds) config.seeds = a.seeds;
  OutputRequest request{a.output.out, a.output.force, "ttql-certify experiment"};
  if (!a.config_file.empty() && a.config_file != "-") request.inputs.add(a.config_file);
  request.progress = a.output.quiet ? nullptr : &err;
  check_output_directory(request);
  const ExperimentResult result = run_experiment(config, a.output.quiet ? nullptr : &err);
  if (const std::string n = removed_notice(write_output_directory(request, experiment_files(result, !a.no_plots))); !n.empty())
    err << request.program << ": " << n << "\n";
  if (!a.output.quiet) out << experiment_table(result);
  out << "written: " << a.output.out << "/\n";
  return kExitDecided;
}

struct AuditArgs {
  std::string input, n = "1,2,5,10,20,50,100,200,500,1000", delta = "1/20", alpha = "1/20", rule = "q-learning",
                     step = "analysis", q0 = "0";
  OutputOptions output{.out = "audit"};
  AuditConfig config;
  bool search = false, runs_given = false;
};

int audit(AuditArgs& a, std::ostream& out, std::ostream& err) {
  if (a.search == !a.input.empty()) throw UsageError("give PAIR.json or --search, not both or neither");
  OutputRequest request{a.output.out, a.output.force, "ttql-certify audit"};
  if (!a.input.empty()) request.inputs.add(a.input);
  request.progress = a.output.quiet ? nullptr : &err;
  if (a.search) return run_audit_search(a.runs_given ? a.config.runs : 200, request, a.output.quiet, out, err);
  AuditConfig cfg = a.config;
  cfg.ns = parse_n_range(a.n);
  cfg.delta = rational_option(a.delta, "--delta");
  cfg.alpha = rational_option(a.alpha, "--alpha");
  if (a.q0 == "qstar") cfg.q0_qstar = true;
  else cfg.q0 = rational_option(a.q0, "--q0");
  cfg.rule = parse_rule(a.rule);
  cfg.step_size = parse_step_size(a.step);
  const std::string bytes = read_pair_input(a.input, kDefaultMaxInputMiB << 20);
  ParseOptions po;
  po.default_name = std::filesystem::path(a.input).stem().string();
  const MdpPair pair = read_mdp_pair(bytes, po);
  check_output_directory(request);
  // As the main run does: a violation found here is outside the paper's assumption.
  const std::string warning = unit_reward_warning(pair, cfg.rule != TargetRule::q_learning);
  if (!warning.empty()) err << "ttql-certify audit: warning: " << warning << "\n";
  const AuditResult r = run_thm1_audit(pair, sha256_hex(bytes), cfg, a.output.quiet ? nullptr : &err);
  const Json cert = audit_certificate_json(r, a.input);
  const OutputFiles files{{"thm1-audit.json", dump_document(cert)}, {"table.txt", audit_table(r)}};
  if (const std::string n = removed_notice(write_output_directory(request, files)); !n.empty())
    err << request.program << ": " << n << "\n";
  if (a.output.json) out << dump_document(cert);
  else
    out << (a.output.quiet ? std::string() : audit_table(r)) << (a.output.quiet || warning.empty() ? "" : "* " + warning + "\n")
        << "certificate: " << a.output.out << "/thm1-audit.json\n";
  for (const auto& row : r.rows)
    if (row.printed.verdict == "undecided" || row.corrected.verdict == "undecided") return kExitUndecided;
  return kExitDecided;
}

}  // namespace

Command add_experiment_command(CLI::App& root, std::ostream& out, std::ostream& err) {
  auto a = std::make_shared<ExperimentArgs>();
  CLI::App* app = root.add_subcommand("experiment", "TTQL runs: the paper's Figure 1, curves and tables");
  app->footer(
      "\nttql-certify experiment: the paper's experiments (Figure 1). A random 50x50 target M0, sources\n"
      "differing from it in gamma (a), r (b), P (c) at increasing distances, and in all three (d-f),\n"
      "each run under every rule (no-safe, mnbe-safe, oracle-safe, sampled-mnbe-safe) next to\n"
      "Q-learning (1/n and rescaled-linear steps, and started from Q_source). --targets T --seeds K\n"
      "repeats it on T generated targets x K sampling seeds: curves are means with 95% t-bands.\n"
      "Writes one CSV per curve (every step: mean, lo, hi), runs.csv (per run: transfers, those\n"
      "with beta > 1), delta-sweep.csv, table.txt, results.json, and the figures (fig1<panel>-<rule>.svg,\n"
      "delta-sweep.svg) with figure1.gp and its .dat files to DIR. docs/experiments.md describes the\n"
      "default configuration and the config file format (ttql-experiment/1).");
  app->add_option("--config", a->config_file,
                  "a ttql-experiment/1 file, '-' for standard input (default: the paper's setting, docs/experiments.md)");
  add_output_options(*app, a->output, {.out = output_directory_help("./experiment"), .quiet = "stdout names the output only"});
  app->add_option("--steps", a->steps, "override the number of steps N")->check(CLI::Range(std::size_t{1}, std::size_t{10000000}));
  app->add_option("--targets", a->targets, "number T of generated target MDPs (generator seeds target.seed + t; default 1)")
      ->check(CLI::Range(std::size_t{1}, kMaxTargetsOrSeeds));
  app->add_option("--seeds", a->seeds, "number K of sampling seeds per target (seed + k; default 1)")
      ->check(CLI::Range(std::size_t{1}, kMaxTargetsOrSeeds));
  app->add_flag("--no-plots", a->no_plots, "skip the SVG figures (no gnuplot needed)");
  return Command{app, "ttql-certify experiment", [a, &out, &err] { return experiment(*a, out, err); },
                 [a] { return a->config_file; }};
}

Command add_audit_command(CLI::App& root, std::ostream& out, std::ostream& err) {
  auto a = std::make_shared<AuditArgs>();
  CLI::App* app = root.add_subcommand("audit", "Theorem 1 audited by simulation, with a thm1.audit certificate");
  app->footer(
      "\nttql-certify audit: Theorem 1 audited by simulation. R independent runs on PAIR.json's target\n"
      "(Q_source = the source's certified Q* for the ttql rules); at each n of the grid, the runs with\n"
      "0 <= beta_i <= 1 (i < n) are counted, and those whose certified E_n exceeds each certified bound,\n"
      "with c_i = gamma beta_i of the run itself: printed  alpha_n E_1 + sqrt(ln(1/delta) S_n / 2), and\n"
      "corrected  alpha_n E_1 + range sqrt(ln(2|S||A|/delta) S_n / 2), range = gamma (r_max - r_min)/(1 - gamma).\n"
      "Per row: the exact p-value P(Bin(m, delta) >= violations), m the runs counted; verdict 'violated' only if Holm's\n"
      "step-down at level alpha over the rows of that bound rejects; 'supported' if the upper confidence\n"
      "limit is at most delta; 'not-refuted' otherwise (no evidence against the bound, not evidence for it).\n"
      "Writes thm1-audit.json (seeds, R, n, delta: enough to re-run it).");
  app->add_option("PAIR.json", a->input, "the MDP pair (its target is learned; its source gives Q_source; '-': stdin)");
  app->add_option("--runs", a->config.runs, "number of independent runs R (default 100)")
      ->each([a](const std::string&) { a->runs_given = true; });
  app->add_option("--n", a->n, "grid of n, e.g. 1..100,1000 or logspace:1..10000:20");
  app->add_option("--delta", a->delta, "Theorem 1's delta in (0,1) (default 1/20)");
  app->add_option("--alpha", a->alpha, "family-wise level of Holm's correction, and 1 - confidence of the Clopper-Pearson intervals (default 1/20)");
  app->add_option("--rule", a->rule, "q-learning (beta = 1), no-safe (Q_target = Q_source; alias ttql), mnbe-safe (Algorithm 2; alias "
                  "ttql-safe), oracle-safe (Delta <= E_n) or sampled-mnbe-safe (docs/experiments.md)");
  app->add_option("--step-size", a->step, "analysis (1/n, default), algorithm1 (1/(t+1)), constant (1/N) or rescaled-linear (1/(1+(1-gamma)n))");
  app->add_option("--seed", a->config.seed, "base seed; run r uses splitmix64(seed + r) (default 1)");
  app->add_option("--q0", a->q0, "Q_0(s,a) for every (s,a): an exact rational (default 0), or qstar for the target's Q*");
  app->add_flag("--search", a->search,
                "instead of PAIR.json: search gamma, Q_0, rule and n on the coin-flip MDP family "
                "for where the stated bound fails (docs/experiments.md)");
  add_output_options(*app, a->output,
                     {.out = output_directory_help("./audit"), .json = "the certificate", .quiet = "stdout names the output only"});
  return Command{app, "ttql-certify audit", [a, &out, &err] { return audit(*a, out, err); },
                 [a] { return a->input == "-" ? std::string("standard input") : a->input; }};
}

}  // namespace ttql
