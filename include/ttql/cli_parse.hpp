// The subcommands' shared CLI11 parsing: --help prints and exits 0, a usage error names
// the subcommand and exits 2.
#pragma once
#include <CLI/CLI.hpp>
#include <ostream>

#include "ttql/cli.hpp"

namespace ttql {

// Returns the exit code to stop with, or -1 when parsing succeeded and the command goes on.
inline int parse_subcommand(CLI::App& app, int argc, const char* const* argv, std::ostream& out, std::ostream& err,
                            const char* name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << app.help();
      return kExitDecided;
    }
    err << "ttql-certify " << name << ": " << e.what() << "\n(run ttql-certify " << name << " --help)\n";
    return kExitBadInput;
  }
  return -1;
}

}  // namespace ttql
