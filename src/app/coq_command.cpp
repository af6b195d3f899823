#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "ttql/app/command_line.hpp"
#include "ttql/core/sha256.hpp"
#include "ttql/coq/coq_regenerate.hpp"
#include "ttql/output/output_dir.hpp"
#include "ttql/mdp/input_file.hpp"
#include "ttql/mdp/pair_reader.hpp"

namespace ttql {
namespace {

constexpr const char* kDescription =
    "\nRegenerates the Coq scripts of a ttql-certify PAIR --coq output directory DIR: the .v files\n"
    "and coq-report.txt that the tool's generator writes from PAIR.json (--mdp, matched by SHA-256\n"
    "against DIR/summary.json; a rates run has none) and DIR's own certificates, written to --out. scripts/check-coq.sh\n"
    "DIR --mdp PAIR.json runs this and accepts DIR's scripts only if each is byte-equal to its\n"
    "regenerated copy (docs/coq.md): a directory's scripts are never trusted as text.\n";

struct CoqArgs {
  std::string dir, mdp;
  OutputOptions output;
  std::size_t max_mib = kDefaultMaxInputMiB;
};

int regenerate(const CoqArgs& a, std::ostream& out) {
  if (a.dir.empty() || a.output.out.empty()) throw UsageError("give DIR and --out OUT (and --mdp PAIR.json for a pair's run); see --help");
  if (a.dir == "-") throw UsageError("DIR '-': a run directory cannot be standard input: name the directory");
  const CoqRunInput run = coq_run_input(a.dir);
  OutputRequest request{a.output.out, a.output.force, "ttql-certify coq"};
  request.inputs.add_directory_entries(a.dir);  // never replace what it regenerates from
  if (!a.mdp.empty()) request.inputs.add(a.mdp);
  if (run.sha256.empty()) {  // a rates run: no pair file
    if (!a.mdp.empty()) throw UsageError(a.dir + " is a ttql-certify rates run: it has no pair file (drop --mdp)");
    check_output_directory(request);
    const auto files = regenerate_coq_scripts(nullptr, "", a.dir);
    write_output_directory(request, files);
    out << "coq: regenerated " << files.size() << " files from the certificates of " << a.dir << " into " << a.output.out << "/\n";
    return kExitDecided;
  }
  if (a.mdp.empty()) throw UsageError(a.dir + " is a run on a pair file: give it with --mdp PAIR.json");
  const std::string bytes = read_pair_input(a.mdp, a.max_mib << 20);
  const std::string sha = sha256_hex(bytes);
  if (sha != run.sha256)
    throw UsageError(a.mdp + " is not the pair file of " + a.dir + " (its SHA-256 is not summary.json's input.sha256)");
  ParseOptions po;
  po.normalize = run.normalized;
  po.default_name = "pair";
  const MdpPair pair = read_mdp_pair(bytes, po);
  check_output_directory(request);
  const auto files = regenerate_coq_scripts(&pair, sha, a.dir);
  write_output_directory(request, files);
  out << "coq: regenerated " << files.size() << " files from " << a.mdp << " and the certificates of " << a.dir << " into "
      << a.output.out << "/\n";
  return kExitDecided;
}

}  // namespace

Command add_coq_command(CLI::App& root, std::ostream& out, std::ostream&) {
  auto a = std::make_shared<CoqArgs>();
  CLI::App* app = root.add_subcommand("coq", "regenerate the Coq scripts of an output directory (check-coq.sh compares them)");
  app->description(kDescription);
  app->add_option("DIR", a->dir, "a ttql-certify PAIR --coq output directory")->required();
  app->add_option("--mdp", a->mdp, "the run's pair file (none for a ttql-certify rates run)");
  add_output_options(*app, a->output, {.out = "where the regenerated files go", .out_required = true});
  app->add_option("--max-input-mib", a->max_mib, "reject pair files larger than this")
      ->check(CLI::Range(std::size_t{1}, std::size_t{65536}));
  return Command{app, "ttql-certify coq", [a, &out] { return regenerate(*a, out); }, [a] { return a->mdp; }};
}

}  // namespace ttql
