// Seeded mutations of valid certificates: every mutation that changes a claim must be
// rejected by the checker, and every original must verify. Links the checker only.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "checker.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const std::string kSource = TTQL_SOURCE_DIR;

// Fields that carry no claim (docs/certificate-spec.md calls them informational), and
// `normalized`, whose flip is harmless for rows that already sum to 1.
bool informational(const std::string& key) {
  return key == "statement" || key == "tool" || key == "reference" || key == "method" || key == "normalized" ||
         key == "affects" || key == "unaffected" || key == "rates";  // summary rows of rates series: see above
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
      if (a.size() < 2 || (doc.contains("instances") && &a == &doc["instances"])) return false;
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

}  // namespace

TEST_CASE("seeded mutations of valid certificates are all rejected") {
  std::mt19937_64 rng(20190127);
  int applied = 0;
  const std::vector<std::pair<std::string, int>> quotas = {
      {"hand-pair", 500}, {"entrywise-counterexample", 300}, {"omega-counterexample", 300}};
  for (const auto& [name, quota] : quotas) {
    const fs::path original = kSource + "/certs/" + name;
    const std::string mdp = kSource + "/examples/" + name + ".json";
    const fs::path work = fs::temp_directory_path() / ("ttql-mutations-" + name);
    fs::remove_all(work);
    fs::copy(original, work);
    REQUIRE(all_verified(chk::Checker(mdp).check_directory(work)));
    std::vector<fs::path> files;
    // Rates certificates claim enclosures: a mutation that only widens one keeps a true claim,
    // so they are covered by the must-reject corpus instead (tests/reject/r13-*).
    for (const auto& e : fs::directory_iterator(work)) {
      const std::string stem = e.path().filename().string();
      const bool rates = stem.rfind("thm", 0) == 0 || stem.rfind("corollary", 0) == 0 || stem.rfind("lemma2", 0) == 0;
      if (!rates && e.path().extension() == ".json") files.push_back(e.path());  // not the Coq scripts
    }
    std::sort(files.begin(), files.end());
    int done = 0;
    for (int attempt = 0; done < quota && attempt < 20000; ++attempt) {
      const fs::path file = files[rng() % files.size()];
      const std::string text = slurp(file);
      Json doc = Json::parse(text);
      std::string what;
      if (!mutate(doc, rng, what) || doc == Json::parse(text)) continue;
      std::ofstream(file, std::ios::binary) << doc.dump(1) << "\n";
      const bool summary = file.filename() == "summary.json";
      chk::Checker checker(mdp);
      const bool verified = summary ? all_verified(checker.check_directory(work)) : checker.check(file).verified;
      INFO(name << "/" << file.filename().string() << ": " << what << "\n" << doc.dump().substr(0, 600));
      REQUIRE_FALSE(verified);
      std::ofstream(file, std::ios::binary) << text;  // restore
      ++done;
      ++applied;
    }
    fs::remove_all(work);
  }
  CHECK(applied >= 1000);
}
