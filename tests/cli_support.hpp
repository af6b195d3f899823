// Runs ttql-certify in-process, as the CLI tests need it.
#pragma once
#include <stdlib.h>
#include <sys/wait.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ttql/app/cli.hpp"

namespace test {

struct Run {
  int code;
  std::string out, err;
};

// ttql-certify ARGS...: exit code, stdout and stderr.
inline Run run(std::vector<std::string> args) {
  args.insert(args.begin(), "ttql-certify");
  std::vector<const char*> argv;
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = ttql::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

// A new directory of this test's own under the system's temporary directory.
inline std::filesystem::path unique_dir(const std::string& label) {
  std::string path = (std::filesystem::temp_directory_path() / ("ttql-test-" + label + "-XXXXXX")).string();
  if (!mkdtemp(path.data())) throw std::runtime_error("mkdtemp failed for " + path);
  return path;
}

// ttql-check DIR --mdp PAIR: its exit code.
inline int checker_exit(const std::filesystem::path& dir, const std::string& pair) {
  const std::string cmd = std::string(TTQL_CHECK_BINARY) + " '" + dir.string() + "' --mdp '" + pair + "' > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace test
