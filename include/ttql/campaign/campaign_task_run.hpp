// One campaign task on disk: whether it is done, and running it with the tool's own executable.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace ttql {

// True iff `dir` is a finished pair directory of the pair whose bytes hash to `pair_sha256`:
// it holds ttql-manifest.json (format ttql-manifest/1 of the main job: "format", "tool",
// "files" and "program" ttql-certify, and no "pending" or "staging" of a run under way), exactly the files that manifest lists besides itself (no other entry), each with
// the SHA-256 it lists, and the listed summary.json names that input hash. Never throws;
// anything unreadable is "not done".
bool task_directory_done(const std::filesystem::path& dir, const std::string& pair_sha256);

// What running a task gave: the exit code of `ttql-certify PAIR --out DIR -q OPTIONS` (-1 if
// it did not exit normally: killed or not started) and its standard error.
struct TaskExit {
  int code = -1;
  std::string stderr_text;
};

// Runs args[0] with args as its argv (posix_spawn; stdin and, unless keep_stdout, stdout from/to
// /dev/null; stderr, and stdout if kept, captured through a temporary file) and waits for it.
TaskExit run_command(const std::vector<std::string>& args, bool keep_stdout);

// Runs `tool pair --out dir -q options...` as a child process (posix_spawn; stdout discarded,
// stderr captured through a temporary file outside the campaign) and waits for it.
TaskExit run_task_process(const std::filesystem::path& tool, const std::filesystem::path& pair, const std::filesystem::path& dir,
                          const std::vector<std::string>& options);

// Runs the task command once on a one-state pair in a temporary directory outside the
// campaign (and removes it): "" if the main job accepts `options` there, else its standard
// error when it refused them (exit 2). Any other outcome is left to the tasks.
std::string probe_task_options(const std::filesystem::path& tool, const std::vector<std::string>& options);

// Writes `bytes` to `path` whole or not at all (a temporary ".tmp-" sibling, then rename),
// unless `path` already holds exactly these bytes. Throws UsageError naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& bytes);

}  // namespace ttql
