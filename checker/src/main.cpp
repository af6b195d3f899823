// ttql-check: verifies ttql-cert/1 certificates independently of the tool that wrote them.
#include <rapidjson/stringbuffer.h>
#include <rapidjson/writer.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

#include "campaign.hpp"
#include "checker.hpp"
#include "limits.hpp"

namespace {
constexpr const char* kHelp =
    "ttql-check PATH... [--mdp PAIR.json]... [--rerun] [--json] [--max-input-mib N]\n\n"
    "Re-derives every claim of ttql-cert/1 certificates (docs/certificate-spec.md) in exact\n"
    "rational arithmetic. PATH is a certificate, a directory with summary.json (its certificates,\n"
    "and that it holds exactly the pair's instances), or a directory of thm1-audit*.json files.\n\n"
    "  --mdp PAIR.json  an MDP pair the certificates may be about (matched by SHA-256); repeatable\n"
    "  --rerun          re-simulate each Theorem 1 audit and compare its counts\n"
    "  --json           a machine-readable report instead of one line per file\n"
    "  --max-input-mib N  accept files up to N MiB and pairs of up to max(10^7, N MiB) digits\n"
    "                   (default 256 and 10^7, each raised to the size of the largest --mdp pair,\n"
    "                   which may be up to max(4096, N) MiB)\n"
    "  --version        the version and the certificate format read\n\n"
    "Each file ends 'verified', 'UNCHECKED' (needs --mdp or --rerun), 'REJECTED' or 'MALFORMED'.\n"
    "Exit codes: 0 every file verified; 3 some file unchecked, none rejected or malformed;\n"
    "4 some certificate rejected, none malformed; 2 malformed, unreadable or unsupported input,\n"
    "a limit of the spec exceeded, or a usage error. 1 is never used.\n";
const char* status(const chk::Result& r) {
  return r.verified ? "verified" : r.code == 3 ? "UNCHECKED" : r.code == 4 ? "REJECTED" : "MALFORMED";
}
}  // namespace

namespace {

// A 10^6-state directory is gigabytes of fresh memory, and where the kernel gives transparent
// huge pages only on request each 4 KiB page is a costly fault; glibc asks for them when its
// tunable glibc.malloc.hugetlb is set at start. So run once more with it, unless it is set
// already (the user's choice, or this is that run), TTQL_HUGE_PAGES=0, or exec fails.
void rerun_with_huge_pages(char** argv) {
#if defined(__GLIBC__) && defined(__linux__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const char* opt_out = std::getenv("TTQL_HUGE_PAGES");
  const std::string saved = tunables ? tunables : "";
  // Tunables are name=value items separated by ':'; only that exact name counts as set.
  for (std::size_t start = 0; start <= saved.size();) {
    const std::size_t end = std::min(saved.find(':', start), saved.size());
    if (saved.compare(start, std::min(saved.find('=', start), end) - start, "glibc.malloc.hugetlb") == 0) return;
    start = end + 1;
  }
  if (opt_out && std::string(opt_out) == "0") return;
  const std::string wanted = saved.empty() ? "glibc.malloc.hugetlb=1" : saved + ":glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", wanted.c_str(), 1) == 0) execv("/proc/self/exe", argv);
  if (tunables) setenv("GLIBC_TUNABLES", saved.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  rerun_with_huge_pages(argv);
  if (argc > 1 && std::string(argv[1]) == "campaign") return chk::campaign_main(argc - 1, argv + 1);  // docs/campaign.md
  std::vector<std::string> paths, mdps;
  bool json = false, rerun = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h" || a == "--version") {
      std::cout << (a == "--version" ? "ttql-check " TTQL_CHECK_VERSION " (reads ttql-cert/1)\n" : kHelp);
      return 0;
    }
    if (a == "--json" || a == "--rerun")
      (a == "--json" ? json : rerun) = true;
    else if ((a == "--mdp" || a == "--max-input-mib") && i + 1 == argc)
      return std::cerr << "ttql-check: " << a << " needs a value\n", 2;
    else if (a == "--mdp" && std::string(argv[i + 1]) == "-")
      return std::cerr << "ttql-check: --mdp -: a pair cannot be read from standard input; give its file\n", 2;
    else if (a == "--mdp")
      mdps.push_back(argv[++i]);
    else if (a == "--max-input-mib") {
      const std::string n = argv[++i];
      constexpr std::size_t kMaxMib = std::size_t{1} << 20;  // 1 TiB: beyond, the shift would not be meaningful
      const bool digits = !n.empty() && n.size() <= 7 && n.find_first_not_of("0123456789") == std::string::npos;
      const std::size_t mib = digits ? std::stoul(n) : 0;
      if (mib == 0 || mib > kMaxMib)
        return std::cerr << "ttql-check: --max-input-mib needs a whole number of MiB in [1, " << kMaxMib << "], not '"
                         << chk::shown(n) << "'\n",
               2;
      chk::input_limits.file_bytes = mib << 20;
      chk::input_limits.pair_digits = std::max<std::size_t>(10000000, mib << 20);
      chk::input_limits.pair_bytes = std::max(chk::input_limits.pair_bytes, mib << 20);
    }
    else if (a == "-")
      return std::cerr << "ttql-check: -: certificates cannot be read from standard input; give files or directories\n", 2;
    else if (!a.empty() && a[0] == '-')
      return std::cerr << "ttql-check: unknown option " << chk::shown(a) << "\n" << kHelp, 2;
    else
      paths.push_back(a);
  }
  if (paths.empty()) return std::cerr << kHelp, 2;
  try {
    chk::Checker checker(mdps, rerun);
    std::vector<std::pair<std::string, chk::Result>> results;
    for (const auto& p : paths) {
      if (!std::filesystem::is_directory(p))
        results.emplace_back(p, checker.check(p));
      else
        for (auto& r : checker.check_directory(p)) results.push_back(std::move(r));
    }
    int code = 0;  // 2 over 4 over 3 over 0
    for (const auto& [file, r] : results)
      if (!r.verified) code = code == 2 || r.code == 2 ? 2 : code == 4 || r.code == 4 ? 4 : 3;
    rapidjson::StringBuffer buffer;
    rapidjson::Writer<rapidjson::StringBuffer> w(buffer);
    auto text = [&](const std::string& s) { w.String(s.data(), static_cast<rapidjson::SizeType>(s.size())); };
    w.StartObject(), w.Key("format"), w.String("ttql-check-report/1"), w.Key("coverage"), w.StartArray();
    for (const auto& [dir, line] : checker.coverage) {  // what each verified pair run evaluated, before the files
      if (!json) std::cout << chk::shown(dir, 4096) << ": " << line << "\n";
      w.StartObject(), w.Key("directory"), text(dir), w.Key("line"), text(line), w.EndObject();
    }
    w.EndArray(), w.Key("files"), w.StartArray();
    for (const auto& [file, r] : results) {
      if (!json)
        std::cout << chk::shown(file, 4096) << ": " << status(r)
                  << (r.verified    ? ""
                      : r.code == 3 ? ": "
                                    : " at " + (r.pointer.empty() ? "/" : r.pointer) + ": ")
                  << r.reason << "\n";
      w.StartObject(), w.Key("file"), text(file), w.Key("verified"), w.Bool(r.verified), w.Key("status"),
          w.String(status(r));
      w.Key("code"), w.Int(r.verified ? 0 : r.code), w.Key("pointer"), text(r.pointer), w.Key("reason"), text(r.reason),
          w.EndObject();
    }
    w.EndArray(), w.Key("verified"), w.Bool(code == 0), w.EndObject();
    if (json) std::cout << buffer.GetString() << "\n";
    for (const auto& f : checker.ignored) std::cerr << "ttql-check: " << f << ": not a certificate (ignored)\n";
    std::cerr << "ttql-check: " << results.size() << " files, "
              << (code == 0   ? "all verified"
                  : code == 3 ? "not all checked"
                              : "not all verified")
              << "\n";
    return code;
  } catch (const std::exception& e) {
    return std::cerr << "ttql-check: " << chk::shown(e.what()) << "\n", 2;
  } catch (const chk::Failure& f) {
    // A file that cannot be opened has no place inside it: the reason names the file.
    return std::cerr << "ttql-check: " << (f.pointer.empty() ? "" : f.pointer + ": ") << f.reason << "\n", 2;
  }
}
