// What the report needs to run another program (ttql-check, Chromium): a private temporary
// directory, a program run with its output captured, and a search of PATH.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ttql {

// A fresh directory (mode 0700, under the system's temporary directory) that only this process
// uses, removed with everything in it when destroyed. Throws UsageError if it cannot be made.
struct PrivateDir {
  std::filesystem::path path;
  PrivateDir();
  ~PrivateDir();
  PrivateDir(const PrivateDir&) = delete;
  PrivateDir& operator=(const PrivateDir&) = delete;
};

// The whole content of a file ("" if it cannot be read).
std::string slurp_file(const std::filesystem::path& p);

// true iff p is a regular file this process may execute.
bool is_executable_file(const std::filesystem::path& p);

// Runs args[0] (a path, not searched in PATH) with args, stdin from /dev/null, stdout and stderr
// into the files `out` and `err`; returns its exit status, or -1 when it did not exit normally.
// With timeout_seconds > 0, a program still running after that long is killed (SIGKILL) and
// UsageError says so. Throws UsageError if it cannot be started.
int run_program(const std::vector<std::string>& args, const std::filesystem::path& out, const std::filesystem::path& err,
                unsigned timeout_seconds = 0);

// The first of `names` that is an executable file in a directory of $PATH, or nullopt.
std::optional<std::filesystem::path> find_in_path(const std::vector<std::string>& names);

// The first `n` lines of `text`, each on a new line indented by two spaces (for messages).
std::string first_lines(const std::string& text, std::size_t n);

}  // namespace ttql
