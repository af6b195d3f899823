#include "ttql/report/subprocess.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cerrno>
#include <chrono>
#include <thread>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ttql/core/errors.hpp"

extern char** environ;

namespace ttql {
namespace fs = std::filesystem;

PrivateDir::PrivateDir() {
  std::string pattern = (fs::temp_directory_path() / "ttql-report-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw UsageError("cannot create a temporary directory in " + fs::temp_directory_path().string());
  path = pattern;
}

PrivateDir::~PrivateDir() {
  std::error_code ec;
  fs::remove_all(path, ec);
}

std::string slurp_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool is_executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

int run_program(const std::vector<std::string>& args, const fs::path& out, const fs::path& err, unsigned timeout_seconds) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw UsageError("cannot run " + args[0] + ": " + std::strerror(rc));
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds);
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, timeout_seconds ? WNOHANG : 0);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw UsageError("cannot wait for " + args[0]);
    if (timeout_seconds && std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      throw UsageError(args[0] + " did not finish within " + std::to_string(timeout_seconds) + " s and was stopped");
    }
    if (timeout_seconds) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::optional<fs::path> find_in_path(const std::vector<std::string>& names) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  for (const auto& name : names) {
    std::istringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
      if (!dir.empty() && is_executable_file(fs::path(dir) / name)) return fs::path(dir) / name;
  }
  return std::nullopt;
}

std::string first_lines(const std::string& text, std::size_t n) {
  std::istringstream in(text);
  std::string line, out;
  for (std::size_t i = 0; i < n && std::getline(in, line); ++i) out += "\n  " + line;
  return out;
}

}  // namespace ttql
