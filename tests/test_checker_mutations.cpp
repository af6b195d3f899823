// Seeded mutations of valid certificate directories: every mutation that changes a claim, and
// every whole-file operation (delete, duplicate, rename, swap, drop a row), must be rejected
// by the checker, and every original must verify. Links the checker only.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdlib.h>

#include "checker.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const std::string kSource = TTQL_SOURCE_DIR;

// A fresh copy of certs/<name> in a directory of its own (removed by the destructor).
struct Copy {
  fs::path root, dir;
  explicit Copy(const std::string& name) {
    std::string tmpl = (fs::temp_directory_path() / "ttql-mutations-XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    root = tmpl, dir = root / name;
    fs::copy(kSource + "/certs/" + name, dir);
  }
  ~Copy() { fs::remove_all(root); }
  void restore(const std::string& name) {
    fs::remove_all(dir);
    fs::copy(kSource + "/certs/" + name, dir);
  }
};

// Fields that carry no claim (docs/certificate-spec.md calls them informational), and
// `normalized`, whose flip is harmless for rows that already sum to 1.
bool informational(const std::string& key) {
  return key == "statement" || key == "tool" || key == "reference" || key == "method" || key == "normalized" ||
         key == "affects" || key == "unaffected";
}

// Every value in the document with its parent and key (or index), claim-bearing ones only.
void collect(Json& j, std::vector<Json*>& values, std::vector<Json*>& arrays) {
  if (j.is_array() && !j.empty()) arrays.push_back(&j);
  if (j.is_object()) {
    for (auto& [k, v] : j.items())
      if (!informational(k)) collect(v, values, arrays);
  } else if (j.is_array()) {
    for (auto& v : j) collect(v, values, arrays);
  } else {
    values.push_back(&j);
  }
}

// Applies one random mutation; returns false if none applies.
bool mutate(Json& doc, std::mt19937_64& rng, std::string& what) {
  std::vector<Json*> values, arrays;
  collect(doc, values, arrays);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  if (values.empty() || arrays.empty()) return false;
  switch (rng() % 4) {
    case 0: {  // flip one digit of a string, or change an integer, or a boolean
      Json& v = *values[pick(values.size())];
      if (v.is_string()) {
        std::string s = v.get<std::string>();
        std::vector<std::size_t> digits;
        for (std::size_t i = 0; i < s.size(); ++i)
          if (std::isdigit(static_cast<unsigned char>(s[i]))) digits.push_back(i);
        if (digits.empty()) return false;
        const std::size_t at = digits[pick(digits.size())];
        s[at] = static_cast<char>('0' + (s[at] - '0' + 1 + pick(9)) % 10);
        v = s;
        what = "digit flip";
      } else if (v.is_number_integer()) {
        v = v.get<long>() + 1;
        what = "integer change";
      } else if (v.is_boolean()) {
        v = !v.get<bool>();
        what = "boolean flip";
      } else {
        return false;
      }
      return true;
    }
    case 1: {  // drop an array entry
      Json& a = *arrays[pick(arrays.size())];
      a.erase(a.begin() + static_cast<std::ptrdiff_t>(pick(a.size())));
      what = "dropped entry";
      return true;
    }
    case 2: {  // swap two different entries
      Json& a = *arrays[pick(arrays.size())];
      // summary.json's rows are a set: their order is no claim
      if (a.size() < 2 || (doc.contains("instances") && &a == &doc["instances"]) || (doc.contains("rates") && &a == &doc["rates"]))
        return false;
      std::size_t i = pick(a.size()), k = pick(a.size());
      if (a[i] == a[k]) return false;
      std::swap(a[i], a[k]);
      what = "swapped entries";
      return true;
    }
    default: {  // change a verdict
      std::vector<Json*> verdicts;
      std::function<void(Json&)> find = [&](Json& j) {
        if (j.is_object())
          for (auto& [k, v] : j.items()) {
            if (k == "verdict" && v.is_string()) verdicts.push_back(&v);
            find(v);
          }
        else if (j.is_array())
          for (auto& v : j) find(v);
      };
      find(doc);
      if (verdicts.empty()) return false;
      Json& v = *verdicts[pick(verdicts.size())];
      const char* all[] = {"holds", "violated", "undecided"};
      std::string next;
      do next = all[pick(3)];
      while (next == v.get<std::string>());
      v = next;
      what = "changed verdict";
      return true;
    }
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool all_verified(const std::vector<std::pair<std::string, chk::Result>>& results) {
  for (const auto& [f, r] : results)
    if (!r.verified) return false;
  return true;
}

std::vector<fs::path> certificates(const fs::path& dir) {  // every *.json but summary.json, sorted
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json" && e.path().filename() != "summary.json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

bool is_rates(const fs::path& p) {
  const std::string stem = p.filename().string();
  return stem.rfind("thm", 0) == 0 || stem.rfind("corollary", 0) == 0 || stem.rfind("lemma2", 0) == 0;
}

}  // namespace

TEST_CASE("seeded mutations of valid certificates are all rejected", "[values]") {
  std::mt19937_64 rng(20190127);
  int applied = 0;
  const std::vector<std::pair<std::string, int>> quotas = {
      {"hand-pair", 500}, {"entrywise-counterexample", 300}, {"omega-counterexample", 300}};
  for (const auto& [name, quota] : quotas) {
    const std::string mdp = kSource + "/examples/" + name + ".json";
    Copy work(name);
    REQUIRE(all_verified(chk::Checker({mdp}, false).check_directory(work.dir)));
    std::vector<fs::path> files;
    // Rates certificates claim enclosures: a mutation that only widens one keeps a true claim,
    // so they are covered by the must-reject corpus instead (tests/reject/r13-*).
    for (const auto& f : certificates(work.dir))
      if (!is_rates(f)) files.push_back(f);
    files.push_back(work.dir / "summary.json");
    int done = 0;
    for (int attempt = 0; done < quota && attempt < 20000; ++attempt) {
      const fs::path file = files[rng() % files.size()];
      const std::string text = slurp(file);
      Json doc = Json::parse(text);
      std::string what;
      if (!mutate(doc, rng, what) || doc == Json::parse(text)) continue;
      std::ofstream(file, std::ios::binary) << doc.dump(1) << "\n";
      const bool summary = file.filename() == "summary.json";
      chk::Checker checker({mdp}, false);
      const bool verified = summary ? all_verified(checker.check_directory(work.dir)) : checker.check(file).verified;
      INFO(name << "/" << file.filename().string() << ": " << what << "\n" << doc.dump().substr(0, 600));
      REQUIRE_FALSE(verified);
      std::ofstream(file, std::ios::binary) << text;  // restore
      ++done;
      ++applied;
    }
  }
  CHECK(applied >= 1000);
}

// The forgeries of a reviewer who edits a directory rather than numbers: each must leave the
// directory not verified (completeness, file names and summary binding, spec rule 12).
TEST_CASE("whole-file operations on certificate directories are all rejected", "[files]") {
  std::mt19937_64 rng(20190128);
  const char* ops[] = {"delete", "duplicate", "rename", "swap", "drop a row"};
  int applied = 0;
  for (const std::string name : {"hand-pair", "omega-counterexample"}) {
    const std::string mdp = kSource + "/examples/" + name + ".json";
    Copy work(name);
    REQUIRE(all_verified(chk::Checker({mdp}, false).check_directory(work.dir)));
    for (int round = 0; round < 6; ++round)
      for (const char* op : ops) {
        work.restore(name);
        const std::vector<fs::path> files = certificates(work.dir);
        const fs::path a = files[rng() % files.size()];
        fs::path b = files[rng() % files.size()];
        while (b == a) b = files[rng() % files.size()];
        const std::string op_name = op;
        std::string what = op_name + " " + a.filename().string();
        if (op_name == "delete") {
          fs::remove(a);
        } else if (op_name == "duplicate") {
          fs::copy_file(a, work.dir / ("copy-" + a.filename().string()));
        } else if (op_name == "rename") {  // to a name the directory lacks, or over another certificate
          const bool over = rng() % 2;
          fs::rename(a, over ? b : work.dir / ("x" + a.filename().string()));
          what += over ? " over " + b.filename().string() : "";
        } else if (op_name == "swap") {
          const std::string ta = slurp(a), tb = slurp(b);
          std::ofstream(a, std::ios::binary) << tb;
          std::ofstream(b, std::ios::binary) << ta;
          what += " with " + b.filename().string();
        } else {  // drop one row of the summary (either list) or of a rates certificate
          std::vector<fs::path> rates;
          for (const auto& f : files)
            if (is_rates(f)) rates.push_back(f);
          const fs::path target = rng() % 2 ? work.dir / "summary.json" : rates[rng() % rates.size()];
          const bool summary = target.filename() == "summary.json";
          REQUIRE((summary || is_rates(target)));
          Json doc = Json::parse(slurp(target));
          Json& rows = summary ? doc[rng() % 2 ? "instances" : "rates"] : doc["rows"];
          rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(rng() % rows.size()));
          std::ofstream(target, std::ios::binary) << doc.dump(1) << "\n";
          what = "drop a row of " + target.filename().string();
        }
        INFO(name << ": " << what);
        CHECK_FALSE(all_verified(chk::Checker({mdp}, false).check_directory(work.dir)));
        ++applied;
      }
  }
  CHECK(applied == 60);
}
