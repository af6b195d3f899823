#include "ttql/campaign/campaign_task_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "ttql/core/input_error.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/sha256.hpp"

extern char** environ;

namespace ttql {
namespace {

bool read_whole(const std::filesystem::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return static_cast<bool>(in) || in.eof();
}

}  // namespace

bool task_directory_done(const std::filesystem::path& dir, const std::string& pair_sha256) {
  try {
    std::error_code ec;
    if (!std::filesystem::is_directory(std::filesystem::symlink_status(dir, ec))) return false;
    std::string text;
    if (!read_whole(dir / "ttql-manifest.json", text)) return false;
    const JsonValue m = read_json_strict(text);
    if (m.kind != JsonValue::Kind::object) return false;
    for (const auto& member : m.members)  // "pending", "staging", "nonce": a run was under way
      if (member.key != "format" && member.key != "tool" && member.key != "program" && member.key != "files") return false;
    const JsonValue *format = m.find("format"), *files = m.find("files"), *program = m.find("program");
    if (!format || format->text != "ttql-manifest/1" || !files || files->kind != JsonValue::Kind::object ||
        (program && program->text != "ttql-certify"))
      return false;
    std::set<std::string> listed{"ttql-manifest.json"};
    for (const auto& [name, sha] : files->members) {
      std::string bytes;
      if (name.find('/') != std::string::npos || !std::filesystem::is_regular_file(std::filesystem::symlink_status(dir / name, ec)) ||
          !read_whole(dir / name, bytes) || sha256_hex(bytes) != sha.text)
        return false;
      if (name == "summary.json") {
        const JsonValue s = read_json_strict(bytes);
        const JsonValue* input = s.kind == JsonValue::Kind::object ? s.find("input") : nullptr;
        const JsonValue* hash = input && input->kind == JsonValue::Kind::object ? input->find("sha256") : nullptr;
        if (!hash || hash->text != pair_sha256) return false;
      }
      listed.insert(name);
    }
    if (!listed.count("summary.json")) return false;
    std::size_t entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      ++entries;
      if (!listed.count(e.path().filename().string())) return false;
    }
    return entries == listed.size();
  } catch (...) {
    return false;
  }
}

TaskExit run_task_process(const std::filesystem::path& tool, const std::filesystem::path& pair, const std::filesystem::path& dir,
                          const std::vector<std::string>& options) {
  // A path that starts with '-' (a campaign named "-rf", --out=-dd) would read as an option.
  const std::string input = pair.string().starts_with('-') ? "./" + pair.string() : pair.string();
  std::vector<std::string> args{tool.string(), input, "--out=" + dir.string(), "-q"};
  args.insert(args.end(), options.begin(), options.end());
  return run_command(args, false);
}

TaskExit run_command(const std::vector<std::string>& command, bool keep_stdout) {
  std::vector<std::string> args = command;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const char* tmpdir = std::getenv("TMPDIR");
  std::string log = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/ttql-campaign-task-XXXXXX";
  const int log_fd = ::mkstemp(log.data());
  TaskExit result;
  if (log_fd < 0) {
    result.stderr_text = "cannot create a temporary file for the task's standard error";
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (keep_stdout) posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
  else posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  posix_spawn_file_actions_addclose(&actions, log_fd);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log_fd);
  if (rc == 0) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (WIFSIGNALED(status))
      result.stderr_text = "killed by signal " + std::to_string(WTERMSIG(status)) +
                           (WTERMSIG(status) == SIGKILL ? " (SIGKILL: out of memory, or killed from outside)" : "") +
                           "; the tasks done are kept, and rerunning the same command redoes this one\n";
  } else {
    result.stderr_text = "cannot start " + args[0] + "\n";
  }
  std::string text;
  if (read_whole(log, text)) result.stderr_text += text;
  ::unlink(log.c_str());
  return result;
}

std::string probe_task_options(const std::filesystem::path& tool, const std::vector<std::string>& options) {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string dir = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/ttql-campaign-probe-XXXXXX";
  if (!::mkdtemp(dir.data())) return "";
  const std::filesystem::path pair = std::filesystem::path(dir) / "probe.json";
  std::ofstream(pair) << R"({"format": "ttql-mdp-pair/1", "name": "probe", )"
                      << R"("source": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}, )"
                      << R"("target": {"gamma": 0.5, "reward": [[1]], "transition": [[[1]]]}})";
  const TaskExit e = run_task_process(tool, pair, std::filesystem::path(dir) / "out", options);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return e.code == 2 ? (e.stderr_text.empty() ? std::string("refused (exit 2)") : e.stderr_text) : "";
}

void write_file_atomically(const std::filesystem::path& path, const std::string& bytes) {
  std::string old;
  std::error_code ec;
  if (std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec)) && read_whole(path, old) && old == bytes) return;
  const std::filesystem::path temp = path.parent_path() / (".tmp-" + path.filename().string() + "-" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << bytes;
    out.close();
    if (!out) {
      std::filesystem::remove(temp, ec);
      throw UsageError("cannot write " + path.string() + " (disk full? permission?)");
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw UsageError("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace ttql
