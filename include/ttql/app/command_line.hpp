// The commands of ttql-certify, each a CLI11 (sub)command with its own options, and what they
// share: parsing, --version, and the option sets every output-writing command has.
// Public so that the other programs (ttql-gen-pair) parse the same way.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <string>

#include "ttql/core/errors.hpp"
#include "ttql/core/rational.hpp"

namespace ttql {

// "ttql-certify 0.1.0"
inline std::string version_text(const char* program = "ttql-certify") { return std::string(program) + " " + TTQL_VERSION; }

// One command: its CLI11 app (the root for the main job, else a subcommand), its options bound
// to state owned by `run`, and the action that runs once the line is parsed. The action returns
// an exit code and may throw: run_cli maps what it throws to an exit code, in one place.
struct Command {
  CLI::App* app;
  std::string program;                 // for messages: "ttql-certify rates"
  std::function<int()> run;
  std::function<std::string()> input;  // the file an InputError is about ("" if none)
};

// The output options every writing command has, declared by add_output_options alone.
struct OutputOptions {
  std::string out;  // --out: a directory or a file; "" where the command derives it
  bool force = false, json = false, quiet = false;
};

// What one command's output options say in --help. `json` names what --json prints instead of
// the table and `quiet` what stdout keeps under -q; nullptr leaves that option out.
struct OutputHelp {
  std::string out;  // --out's description (output_directory_help for a directory)
  std::string force = "write into an output directory that holds other files too (they are kept)";
  const char* json = nullptr;
  const char* quiet = nullptr;
  bool out_required = false;
  // --out names one file, and '-' is standard output; else --out is a directory and '-' is
  // refused (it would be a directory named "-").
  bool single_file = false;
};

// "output directory (default ./DIR; only files ttql-certify wrote there are replaced)"
std::string output_directory_help(const std::string& default_dir);

// Declares --out, --force and, where `help` describes them, --json and -q,--quiet, all bound
// to `options`. An empty --out is refused: a mistake (`--out "$DIR"` with DIR unset), not
// "the default"; so is `--out -` for a directory (help.single_file false).
void add_output_options(CLI::App& app, OutputOptions& options, const OutputHelp& help);

// The text of an input file option's value (--config, --beta-file), or of standard input when it
// is "-": at most max_bytes, else UsageError naming `option` (read_file_limited's errors for a file).
std::string read_text_input(const std::string& path, std::size_t max_bytes, const std::string& option);

// --normalize-tolerance's value: one exact rational >= 0; UsageError naming the option otherwise.
Rational tolerance_option(const std::string& text);

// Each adds its command to `root` (the main job: to root itself) and writes to out and err.
Command add_certify_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_rates_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_experiment_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_audit_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_import_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_report_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_coq_command(CLI::App& root, std::ostream& out, std::ostream& err);
Command add_campaign_command(CLI::App& root, std::ostream& out, std::ostream& err);

// Parses argv for a standalone program (ttql-gen-pair): returns the exit code to stop with
// (--help and --version print and give 0, a usage error is named and gives 2), or -1 when the
// program goes on.
inline int parse_command_line(CLI::App& app, int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                              const std::string& name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << "\n";
    return kExitDecided;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << app.help();
      return kExitDecided;
    }
    err << name << ": " << e.what() << "\n(run " << name << " --help)\n";
    return kExitBadInput;
  }
  return -1;
}

}  // namespace ttql
