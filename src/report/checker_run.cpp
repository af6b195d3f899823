#include "ttql/report/checker_run.hpp"

#include <fstream>
#include <set>

#include "ttql/core/input_error.hpp"
#include "ttql/report/subprocess.hpp"

namespace ttql {
namespace fs = std::filesystem;

fs::path find_checker(const std::string& given, const fs::path& self) {
  if (!given.empty()) {
    if (!is_executable_file(given)) throw UsageError("--checker " + given + ": not an executable file");
    return fs::absolute(given);
  }
  const fs::path dir = self.parent_path();
  for (const fs::path& p : {dir / "ttql-check", dir / "checker" / "ttql-check"})
    if (is_executable_file(p)) return p;
  throw UsageError("ttql-check not found (looked at " + (dir / "ttql-check").string() + " and " +
                   (dir / "checker" / "ttql-check").string() + "): build it (cmake --build build --target ttql-check) or pass --checker PATH");
}

std::optional<fs::path> pair_file_for(const std::string& sha256, const std::map<fs::path, std::string>& mdp_sha256) {
  for (const auto& [path, sha] : mdp_sha256)
    if (sha == sha256) return path;
  return std::nullopt;
}

CheckOutcome verify_run(const fs::path& checker, const RunDirectory& run, const std::vector<fs::path>& mdps) {
  if (run.kind == RunKind::experiment) throw std::logic_error("verify_run: an experiment has no certificates");
  PrivateDir tmp;
  const fs::path copy = tmp.path / "run";
  fs::create_directory(copy);
  for (const auto& [name, bytes] : run.files) {
    std::ofstream f(copy / name, std::ios::binary);
    f << bytes;
    if (!f.flush()) throw UsageError("cannot write a private copy of " + (run.path / name).string() + " for the checker");
  }
  std::vector<std::string> args{checker.string(), "--json"};
  std::set<std::string> expected(run.certificates.begin(), run.certificates.end());
  if (run.kind == RunKind::audit) {
    for (const auto& c : run.certificates) args.push_back((copy / c).string());
  } else {
    args.push_back(copy.string());
    expected.insert("summary.json");
  }
  std::string shown_options;
  for (const auto& m : mdps) {
    args.insert(args.end(), {"--mdp", fs::absolute(m).string()});
    shown_options += " --mdp " + m.string();
  }
  if (run.kind == RunKind::audit) {
    args.push_back("--rerun");
    shown_options += " --rerun";
  }
  const int code = run_program(args, tmp.path / "out", tmp.path / "err");
  const std::string out = slurp_file(tmp.path / "out"), err = slurp_file(tmp.path / "err");
  const std::string who = run.path.string() + ": ttql-check (" + checker.string() + ")";

  Json report;
  try {
    report = Json::parse(out);
  } catch (const std::exception&) {
    throw UsageError(who + " exited " + std::to_string(code) + " without a ttql-check-report/1 on stdout; it is not the checker, or it failed:" +
                     first_lines(err, 5));
  }
  if (!report.is_object() || report.value("format", "") != "ttql-check-report/1" || !report.contains("files") || !report["files"].is_array())
    throw UsageError(who + " printed no ttql-check-report/1: it is not the checker this report needs");
  std::set<std::string> verified;
  std::string reasons;
  for (const auto& f : report["files"]) {
    const std::string name = fs::path(f.value("file", "")).filename().string();
    if (f.value("verified", false)) verified.insert(name);
    else if (reasons.size() < 2000)
      reasons += "\n  " + name + ": " + (f.value("code", 0) == 2 ? "MALFORMED" : "REJECTED") + " at " +
                 (f.value("pointer", "").empty() ? "/" : f.value("pointer", "")) + ": " + f.value("reason", "");
  }
  if (code != 0 || !reasons.empty())
    throw UsageError(who + " did not verify it (exit " + std::to_string(code) + "); the report shows only verified certificates:" +
                     reasons + (reasons.empty() ? first_lines(err, 5) : ""));
  for (const auto& name : expected)
    if (!verified.count(name)) throw UsageError(who + " exited 0 but did not report " + name + " as verified");
  CheckOutcome outcome;
  outcome.verified = verified.size();
  outcome.command = "ttql-check --json " + run.path.string() + shown_options;
  return outcome;
}

}  // namespace ttql
