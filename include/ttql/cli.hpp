// The `ttql-certify` command line, callable in-process so that tests can drive it.
#pragma once
#include <ostream>

namespace ttql {

// Exit codes (also in --help and docs/certificate-spec.md).
enum ExitCode : int {
  kExitDecided = 0,      // every instance decided (holds or violated)
  kExitBadInput = 2,     // usage error or rejected input; nothing written
  kExitUndecided = 3,    // some instance undecided
  kExitInternal = 5,     // two methods disagreed or an invariant failed: a bug
};

// Runs the tool as `ttql-certify argv[1..]`, writing the table or JSON to `out` and
// errors and progress to `err`. Returns one of ExitCode.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace ttql
