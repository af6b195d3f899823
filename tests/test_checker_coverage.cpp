// Issue 26: summary.json's counts_by_scope and coverage are re-derived by the checker, so a
// directory cannot claim more than it evaluated: a wrong scoped count or an edited coverage text
// is rejected, and a run passed off as --no-rates or as a smaller grid verifies only with a
// coverage, and a printed "covers:" line, that say so. Links the checker; runs both binaries.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdlib.h>

#include "checker.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const std::string kSource = TTQL_SOURCE_DIR, kHand = kSource + "/examples/hand-pair.json";
const std::string kDefaultGridRates = "rates for beta* 1, delta/mne(0) on n = 1..100,1000,10000,100000,1000000";

struct Work {  // a scratch directory, removed by the destructor
  fs::path root;
  Work() {
    std::string tmpl = (fs::temp_directory_path() / "ttql-coverage-XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    root = tmpl;
  }
  ~Work() { fs::remove_all(root); }
  fs::path copy_of_hand_pair() const {
    fs::copy(kSource + "/certs/hand-pair", root / "hand-pair");
    return root / "hand-pair";
  }
};

Json read(const fs::path& p) {
  std::ifstream in(p);
  return Json::parse(in);
}
void write(const fs::path& p, const Json& doc) { std::ofstream(p, std::ios::binary) << doc.dump(1) << "\n"; }

// stdout of a shell command, and its exit status.
std::pair<std::string, int> shell(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

// The checker's result for the directory's summary.json (checked last), and its covers line.
struct Outcome {
  chk::Result summary;
  std::string covers;
};
Outcome check(const fs::path& dir) {
  chk::Checker checker({kHand}, false);
  const auto results = checker.check_directory(dir);
  for (std::size_t i = 0; i + 1 < results.size(); ++i) REQUIRE(results[i].second.verified);  // the certificates
  return {results.back().second, checker.coverage.empty() ? "" : checker.coverage.back().second};
}

// Both counts of a summary from its rows (a rates row counts each of its n; "value" rows none).
void recount(Json& s) {
  Json by = Json::object();
  for (const char* scope : {"pair", "paper"}) {
    Json c{{"holds", 0}, {"violated", 0}, {"undecided", 0}};
    for (const auto& row : s[scope == std::string("pair") ? "instances" : "rates"])
      if (row["verdict"] != "value")
        c[row["verdict"].get<std::string>()] = c[row["verdict"].get<std::string>()].get<int>() + row["params"].value("points", 1);
    by[scope] = c;
  }
  s["counts_by_scope"] = by;
  for (const char* v : {"holds", "violated", "undecided"}) s["counts"][v] = by["pair"][v].get<int>() + by["paper"][v].get<int>();
}

bool is_rates(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("thm", 0) == 0 || name.rfind("corollary", 0) == 0;
}

}  // namespace

TEST_CASE("a wrong count by scope is rejected, even when the two add up to counts", "[coverage]") {
  Work work;
  const fs::path dir = work.copy_of_hand_pair();
  const Json original = read(dir / "summary.json");
  REQUIRE(check(dir).summary.verified);
  // pair + paper = counts: a pair violation moved into the paper scope keeps the total.
  CHECK(original["counts_by_scope"]["pair"]["holds"].get<int>() + original["counts_by_scope"]["paper"]["holds"].get<int>() ==
        original["counts"]["holds"].get<int>());
  Json moved = original;
  moved["counts_by_scope"]["pair"]["holds"] = moved["counts_by_scope"]["pair"]["holds"].get<int>() - 1;
  moved["counts_by_scope"]["paper"]["holds"] = moved["counts_by_scope"]["paper"]["holds"].get<int>() + 1;
  write(dir / "summary.json", moved);
  Outcome o = check(dir);
  CHECK_FALSE(o.summary.verified);
  CHECK(o.summary.pointer == "/counts_by_scope/pair/holds");
  CHECK(o.covers.empty());  // no covers line for a directory that does not verify
  Json missing = original;
  missing.erase("counts_by_scope");  // a summary of an earlier draft: rejected
  write(dir / "summary.json", missing);
  o = check(dir);
  CHECK(o.summary.pointer == "/counts_by_scope");
  CHECK(o.summary.reason == "missing field");
}

TEST_CASE("an edited coverage text is rejected at /coverage", "[coverage]") {
  Work work;
  const fs::path dir = work.copy_of_hand_pair();
  const Json original = read(dir / "summary.json");
  REQUIRE(original["coverage"]["evaluated"][1] == kDefaultGridRates);
  const std::vector<std::pair<std::string, std::function<void(Json&)>>> edits = {
      {"/coverage/evaluated/1", [](Json& c) { c["evaluated"][1] = kDefaultGridRates + ",10000000"; }},
      {"/coverage/evaluated/0", [](Json& c) { std::swap(c["evaluated"][0], c["evaluated"][1]); }},
      {"/coverage/not_evaluated/0", [](Json& c) { c["not_evaluated"] = Json::array(); }},
      {"/coverage/not_evaluated/1", [](Json& c) { c["not_evaluated"].push_back("nothing else"); }},
      {"/coverage/evaluated/2", [](Json& c) { c["evaluated"].push_back("Theorem 1 audit (ttql-certify audit)"); }},
      {"/coverage/not_evaluated", [](Json& c) { c.erase("not_evaluated"); }},
  };
  for (const auto& [pointer, edit] : edits) {
    Json doc = original;
    edit(doc["coverage"]);
    write(dir / "summary.json", doc);
    const Outcome o = check(dir);
    INFO(pointer << ": " << o.summary.pointer << ": " << o.summary.reason);
    CHECK_FALSE(o.summary.verified);
    CHECK(o.summary.pointer == pointer);
  }
}

TEST_CASE("a run passed off as --no-rates or as a smaller grid verifies only saying so", "[coverage]") {
  Work work;
  const fs::path dir = work.copy_of_hand_pair();
  Json summary = read(dir / "summary.json");
  CHECK(check(dir).covers == "covers: " + summary["coverage"]["evaluated"][0].get<std::string>() + "; " + kDefaultGridRates +
                                 "; not evaluated: Theorem 1 audit (ttql-certify audit)");

  SECTION("--no-rates: the rates files deleted, the summary fixed") {
    for (const auto& e : fs::directory_iterator(dir))
      if (is_rates(e.path())) fs::remove(e.path());
    summary.erase("rates_n_evaluated");
    summary["rates"] = Json::array();
    recount(summary);
    write(dir / "summary.json", summary);
    Outcome o = check(dir);  // the coverage still claims the rates
    CHECK(o.summary.pointer == "/coverage/evaluated/1");
    summary["coverage"]["evaluated"].erase(1);
    summary["coverage"]["not_evaluated"] = Json::array({"rates (--no-rates)", "Theorem 1 audit (ttql-certify audit)"});
    write(dir / "summary.json", summary);
    o = check(dir);
    CHECK(o.summary.verified);
    CHECK_THAT(o.covers, Catch::EndsWith("; not evaluated: rates (--no-rates); Theorem 1 audit (ttql-certify audit)"));
  }

  SECTION("a smaller grid: the rates files replaced by those of --rates-n 1..10, the summary fixed") {
    const fs::path small = work.root / "small";
    REQUIRE(shell(std::string(TTQL_CERTIFY_BINARY) + " '" + kHand + "' --out '" + small.string() + "' --rates-n 1..10 -q").second == 0);
    for (const auto& e : fs::directory_iterator(dir))
      if (is_rates(e.path())) fs::remove(e.path());
    for (const auto& e : fs::directory_iterator(small))
      if (is_rates(e.path())) fs::copy_file(e.path(), dir / e.path().filename());
    const Json small_summary = read(small / "summary.json");
    summary["rates_n_evaluated"] = "1..10";
    summary["rates"] = small_summary["rates"];
    recount(summary);
    write(dir / "summary.json", summary);
    Outcome o = check(dir);  // the coverage still claims the default grid
    CHECK_FALSE(o.summary.verified);
    CHECK(o.summary.pointer == "/coverage/evaluated/1");
    summary["coverage"] = small_summary["coverage"];
    write(dir / "summary.json", summary);
    o = check(dir);
    REQUIRE(o.summary.verified);
    const std::string names_it = "rates for beta* 1, delta/mne(0) on n = 1..10; not evaluated: rates at n = "
                                 "11..100,1000,10000,100000,1000000 of the default grid (--rates-n); Theorem 1 audit";
    CHECK_THAT(o.covers, Catch::Contains(names_it));
    // ttql-check prints it, before the files' lines, and in --json.
    const auto [out, code] = shell(std::string(TTQL_CHECK_BINARY) + " '" + dir.string() + "' --mdp '" + kHand + "' 2>/dev/null");
    CHECK(code == 0);
    CHECK(out.rfind(dir.string() + ": covers: Q* of the 8 corners' distinct MDPs (8)", 0) == 0);
    CHECK_THAT(out, Catch::Contains(names_it));
    const auto [json, json_code] =
        shell(std::string(TTQL_CHECK_BINARY) + " --json '" + dir.string() + "' --mdp '" + kHand + "' 2>/dev/null");
    CHECK(json_code == 0);
    CHECK(Json::parse(json)["coverage"] == Json::array({{{"directory", dir.string()}, {"line", o.covers}}}));
  }
}
