// ttql-check: verifies ttql-cert/1 certificates independently of the tool that wrote them.
#include <iostream>
#include <nlohmann/json.hpp>

#include "checker.hpp"

namespace {
constexpr const char* kHelp =
    "ttql-check PATH... [--mdp PAIR.json] [--json]\n\n"
    "Re-derives every claim of ttql-cert/1 certificates (docs/certificate-spec.md) in exact\n"
    "rational arithmetic, from the MDP pair and each certificate's witness. PATH is a\n"
    "certificate file or a directory holding summary.json (all its certificates are checked).\n"
    "Certificates named by a checked one (qstar, delta) are checked too.\n\n"
    "  --mdp PAIR.json  the ttql-mdp-pair/1 file the certificates were made from\n"
    "  --json           print a machine-readable report instead of verdict lines\n\n"
    "stdout ends with one verdict line per file: 'verified', 'REJECTED' or 'MALFORMED'.\n"
    "Exit codes:\n"
    "  0  every file verified\n"
    "  4  some well-formed certificate was rejected (and nothing was malformed)\n"
    "  2  malformed, unsupported or unreadable input, or a usage error\n"
    "  (1 is never used: a stray error path must not look like a verdict.)\n";
}

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  std::optional<std::string> mdp;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kHelp;
      return 0;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--mdp" && i + 1 < argc) {
      mdp = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "ttql-check: unknown option " << a << "\n" << kHelp;
      return 2;
    } else {
      paths.push_back(a);
    }
  }
  if (paths.empty()) {
    std::cerr << kHelp;
    return 2;
  }
  try {
    chk::Checker checker(mdp);
    std::vector<std::pair<std::string, chk::Result>> results;
    for (const auto& p : paths) {
      if (std::filesystem::is_directory(p)) {
        auto r = checker.check_directory(p);
        results.insert(results.end(), r.begin(), r.end());
      } else {
        results.emplace_back(p, checker.check(p));
      }
    }
    int code = 0;
    nlohmann::ordered_json report{{"format", "ttql-check-report/1"}, {"files", nlohmann::ordered_json::array()}};
    for (const auto& [file, r] : results) {
      if (!r.verified) code = (code == 2 || r.code == 2) ? 2 : 4;
      report["files"].push_back({{"file", file}, {"verified", r.verified}, {"code", r.code}, {"pointer", r.pointer}, {"reason", r.reason}});
    }
    report["verified"] = code == 0;
    if (json) {
      std::cout << report.dump(1) << "\n";
    } else {
      for (const auto& [file, r] : results) {
        if (r.verified) std::cout << file << ": verified\n";
        else
          std::cout << file << ": " << (r.code == 2 ? "MALFORMED" : "REJECTED") << " at "
                    << (r.pointer.empty() ? "/" : r.pointer) << ": " << r.reason << "\n";
      }
    }
    std::cerr << "ttql-check: " << results.size() << " files, " << (code == 0 ? "all verified" : "not all verified") << "\n";
    return code;
  } catch (const std::exception& e) {
    std::cerr << "ttql-check: " << e.what() << "\n";
    return 2;
  } catch (const chk::Failure& f) {
    std::cerr << "ttql-check: " << f.pointer << ": " << f.reason << "\n";
    return 2;
  }
}
