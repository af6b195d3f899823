// The tool's error types and the one mapping from an error to an exit code.
//
//   UsageError        the user's side: a bad option, rejected input, an output path that
//                     cannot be used (permission, disk full, a file where a directory is
//                     needed). Exit 2, nothing written.
//   InputError        a UsageError about input data, with the JSON pointer (input_error.hpp).
//   ConsistencyError  two independent methods disagreed. Exit 5: a bug in this tool.
//   anything else     an unexpected failure. Exit 5: a bug in this tool.
#pragma once
#include <ostream>
#include <stdexcept>
#include <string>

#include "ttql/core/input_error.hpp"

namespace ttql {

// Exit codes of every ttql-certify command (also in --help and README.md).
enum ExitCode : int {
  kExitDecided = 0,    // every instance decided (holds or violated)
  kExitViolated = 1,   // with --fail-on-violation: every instance decided, some violated
  kExitBadInput = 2,   // usage error, rejected input or unusable output path; nothing written
  kExitUndecided = 3,  // some instance undecided
  kExitInternal = 5,   // two methods disagreed or an invariant failed: a bug
};

// Two independent methods disagreed (e.g. the reference value iteration outside the exact Q*).
// Always a bug in this tool, never a finding about the paper.
struct ConsistencyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A broken precondition or invariant of the code: always a bug in this tool (exit 5), never
// the user's input, which is a UsageError or InputError (exit 2). Thrown by TTQL_EXPECT.
struct PreconditionError : std::logic_error {
  using std::logic_error::logic_error;
};

// Throws PreconditionError "<function>: <message>" unless `condition` holds.
#define TTQL_EXPECT(condition, message)                                                  \
  do {                                                                                   \
    if (!(condition)) throw ::ttql::PreconditionError(std::string(__func__) + ": " + (message)); \
  } while (0)

// Prints the current exception (call only inside a catch block) as
// "<program>: <message>" on `err` and returns its exit code as listed above. `input`, if
// not empty, names the file an InputError is about.
int report_current_exception(std::ostream& err, const std::string& program, const std::string& input = "");

}  // namespace ttql
