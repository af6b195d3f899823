#include <CLI/CLI.hpp>
#include <memory>
#include <stdexcept>
#include <vector>

#include "ttql/app/command_line.hpp"
#include "ttql/core/excerpt.hpp"
#include "ttql/core/input_error.hpp"
#include "ttql/output/output_file.hpp"
#include "ttql/mdp/input_file.hpp"
#include "ttql/mdp/prism_import.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {
namespace {

constexpr const char* kPrismHelp =
    "Reads two MDPs in PRISM's explicit format (prism -exportmodel M.tra,srew,trew) or Storm's\n"
    "explicit input format (`import storm` is the same command), exactly: every number is a\n"
    "rational read from its text, never a double. A .tra file is PRISM's header line\n"
    "\"states choices transitions\" or Storm's \"mdp\" (or neither), then \"s choice s' p [action]\";\n"
    "state rewards are PRISM's .srew (a header \"states nonzeros\", then \"s r\") or Storm's\n"
    ".state.rew (\"s r\" only); transition rewards PRISM's .trew or Storm's .trans.rew\n"
    "(\"s choice s' r\"). Choice k of state s becomes action k (so every state needs the same\n"
    "number of choices), r(s, a) = r(s) + sum_s' P(s'|s,a) R(s,a,s'), and each row must sum to\n"
    "exactly 1 (or use --normalize). Writes OUT (a ttql-mdp-pair/1 file) atomically; an\n"
    "existing OUT is replaced only with --force, and never one of the input files.\n"
    "docs/input-format.md, \"Importing from numpy, PRISM and Storm\".";

constexpr const char* kFooter =
    "\nExit codes: 0 written; 2 usage error or rejected input (FILE:LINE and the reason;\n"
    "nothing is written); 5 internal inconsistency (a bug, please report).\n";

// TRA,SREW or TRA,SREW,TREW; SREW may be empty when TREW is given (no state rewards).
PrismFiles model_files(const std::string& text, const char* option) {
  std::vector<std::string> names{""};
  for (char c : text) {
    if (c == ',') names.emplace_back();
    else names.back().push_back(c);
  }
  const bool shape = (names.size() == 2 && !names[1].empty()) || (names.size() == 3 && !names[2].empty());
  if (!shape || names[0].empty())
    throw std::invalid_argument(std::string(option) + " must be TRA,SREW or TRA,SREW,TREW (TRA,,TREW without state rewards), not '" +
                                text + "'");
  // '-' means standard input elsewhere; several files cannot come from it, so it is no name here.
  for (const std::string& n : names)
    if (n == "-") throw std::invalid_argument(std::string(option) + ": '-' (standard input) cannot be one of the files: name them");
  return PrismFiles{names[0], names[1], names.size() == 3 ? names[2] : ""};
}

Rational gamma_option(const std::string& text, const char* option) {
  std::string why;
  auto g = parse_rational(text, why);
  if (!g || *g < 0 || *g >= 1)
    throw std::invalid_argument(std::string(option) + " must be an exact rational in [0, 1), not '" + text + "'" +
                                (why.empty() ? "" : " (" + why + ")"));
  return *g;
}

struct ImportArgs {
  std::string source, target, gamma_source, gamma_target, normalize_tolerance;
  OutputOptions output;
  PrismImportOptions options;
  std::size_t max_mib = kDefaultMaxInputMiB;
};

int import_prism(ImportArgs& a, std::ostream& out) {
  a.options.max_bytes = a.max_mib << 20;
  if (!a.normalize_tolerance.empty()) a.options.normalize_tolerance = tolerance_option(a.normalize_tolerance);
  const PrismFiles source = model_files(a.source, "--source"), target = model_files(a.target, "--target");
  if (a.output.out.empty()) throw UsageError("--out must name the pair file to write, or be '-' for standard output");
  const bool to_stdout = a.output.out == "-";
  FileOutputRequest output{a.output.out, a.output.force, "ttql-certify import", {}, ""};
  for (const PrismFiles* f : {&source, &target})
    for (const std::string* name : {&f->transitions, &f->state_rewards, &f->transition_rewards})
      if (!name->empty()) output.inputs.add(*name);
  if (!to_stdout) check_output_file(output);  // before any work
  const std::string document = import_prism_pair(source, target, gamma_option(a.gamma_source, "--gamma-source"),
                                                 gamma_option(a.gamma_target, "--gamma-target"), a.options);
  if (to_stdout) {  // the pair file itself, nothing else, so that it can be piped: ... --out - | ttql-certify -
    out << document;
    return kExitDecided;
  }
  write_output_file(output, document);
  out << "wrote " << excerpt(a.output.out) << "\n";
  return kExitDecided;
}

}  // namespace

Command add_import_command(CLI::App& root, std::ostream& out, std::ostream&) {
  auto a = std::make_shared<ImportArgs>();
  CLI::App* app = root.add_subcommand("import", "an MDP pair from another tool's files (PRISM, Storm), as a ttql-mdp-pair/1 file");
  app->footer(kFooter);
  app->require_subcommand(1);
  CLI::App* prism =
      app->add_subcommand("prism", "PRISM's or Storm's explicit MDP files: .tra, state and transition rewards (import prism --help)");
  prism->alias("storm");
  prism->footer(std::string("\n") + kPrismHelp + "\n" + kFooter);
  prism->add_option("--source", a->source, "S.tra,S.srew[,S.trew]: the source MDP M1 (its transitions, state rewards and optional "
                    "transition rewards; S.tra,,S.trew without state rewards)")->required();
  prism->add_option("--target", a->target, "T.tra,T.srew[,T.trew]: the target MDP M2")->required();
  prism->add_option("--gamma-source", a->gamma_source, "the source's discount factor, an exact rational in [0, 1)")->required();
  prism->add_option("--gamma-target", a->gamma_target, "the target's discount factor")->required();
  add_output_options(*prism, a->output,
                     {.out = "the pair file to write ('-': standard output); an existing file is replaced only with --force, "
                             "and never an input",
                      .force = "replace an existing --out file",
                      .out_required = true,
                      .single_file = true});
  prism->add_option("--name", a->options.name, "the pair's name (default: none, so ttql-certify uses OUT's stem)");
  prism->add_flag("--normalize", a->options.normalize,
                  "divide each row by its exact sum where |sum - 1| is at most --normalize-tolerance, instead of rejecting it");
  prism->add_option("--normalize-tolerance", a->normalize_tolerance,
                    "the largest |sum - 1| --normalize rescales, an exact rational (default 1/1000000)")
      ->needs("--normalize");
  prism->add_option("--max-input-mib", a->max_mib,
                    "refuse input files larger than this (default " + std::to_string(kDefaultMaxInputMiB) + ")")
      ->check(CLI::Range(std::size_t{1}, std::size_t{65536}));
  // An InputError's place is FILE:LINE itself, so no input file is named before it.
  return Command{app, "ttql-certify import", [a, &out] { return import_prism(*a, out); }, {}};
}

}  // namespace ttql
