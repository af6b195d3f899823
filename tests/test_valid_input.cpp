// Issue 17: ordinary valid inputs that once ended in exit 5, runaway memory or certificates
// the checker rejected. Each is decided (exit 0 or 3) and verified by ttql-check.
#include <catch2/catch.hpp>
#include "ttql/core/rational.hpp"
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "ttql/mdp/random_mdp.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using ttql::Rational;

namespace {

// A 1x1 pair: source gamma, reward; target gamma, reward (JSON values, strings quoted).
std::string one_state_pair(const std::string& g1, const std::string& r1, const std::string& g2, const std::string& r2) {
  return R"({"source": {"gamma": )" + g1 + R"(, "reward": [[)" + r1 + R"(]], "transition": [[[1]]]},
             "target": {"gamma": )" + g2 + R"(, "reward": [[)" + r2 + R"(]], "transition": [[[1]]]}})";
}

fs::path write_pair(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "pair.json";
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::uintmax_t directory_bytes(const fs::path& dir) {
  std::uintmax_t total = 0;
  for (const auto& e : fs::directory_iterator(dir)) total += fs::file_size(e.path());
  return total;
}

// Runs the default command (plus `extra`) on the pair and requires a decision and a verified
// output directory; returns the run.
test::Run decided_and_verified(const fs::path& dir, const fs::path& pair, std::vector<std::string> extra) {
  std::vector<std::string> args{pair.string(), "--out", (dir / "out").string(), "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  test::Run r = test::run(args);
  INFO(r.err);
  CHECK((r.code == 0 || r.code == 3));
  if (r.code == 0 || r.code == 3) CHECK(test::checker_exit(dir / "out", pair.string()) == 0);
  return r;
}

}  // namespace

TEST_CASE("tiny target rewards (large c = gamma beta*): rates certificates stay small and verify") {
  // R = 1e-9 once exited 5 ("interval endpoint is not finite"), 1e-6 wrote 38 MB on this grid
  // (gigabytes on the default one), 1e-5 wrote endpoints the checker refused.
  for (const char* reward : {"\"1e-9\"", "\"1e-6\"", "\"1e-5\""}) {
    INFO("target reward " << reward);
    const fs::path dir = test::unique_dir("tiny-reward");
    const fs::path pair = write_pair(dir, one_state_pair("\"1/2\"", "1", "\"1/2\"", reward));
    decided_and_verified(dir, pair, {"--rates-n", "1,2,3,100"});
    CHECK(directory_bytes(dir / "out") < 400000);
    json cert = json::parse(std::ifstream(dir / "out" / "thm3-middle-c1_2.json"));  // beta* = 1
    CHECK(cert["rows"].size() == 4);
    fs::remove_all(dir);
  }
}

TEST_CASE("gamma whose nearest double is 1, and Q* at the edge of double range: every mode decides") {
  struct Case {
    std::string gamma, reward;
    std::vector<std::string> modes;
  };
  const std::vector<Case> cases = {
      {"\"0.99999999999999995\"", "1", {"auto", "exact", "enclose"}},  // once "sparse LU failed" (exit 5)
      {"\"0.9999999999999999\"", "1", {"enclose"}},                    // gamma rounded up to 1.0
      {"\"1/2\"", "\"9e307\"", {"auto", "exact", "enclose"}},          // Q* = 1.8e308 > DBL_MAX
  };
  for (const auto& c : cases)
    for (const auto& mode : c.modes) {
      INFO("gamma " << c.gamma << " reward " << c.reward << " mode " << mode);
      const fs::path dir = test::unique_dir("double-edge");
      const fs::path pair = write_pair(dir, one_state_pair(c.gamma, c.reward, "\"1/2\"", "1"));
      decided_and_verified(dir, pair, {"--mode", mode, "--no-rates"});
      fs::remove_all(dir);
    }
}

TEST_CASE("JSON numbers beyond double range are read from their text by both tools") {
  const fs::path dir = test::unique_dir("json-1e400");
  // once "number overflow" (exit 2), although "1e400" as a string was accepted
  const fs::path pair = write_pair(dir, one_state_pair("0.5", "1e400", "0.5", "-2.5E+400"));
  decided_and_verified(dir, pair, {"--no-rates"});
  json q = json::parse(std::ifstream(dir / "out" / "qstar-source.json"));
  CHECK(q["q"][0][0]["lo"] == "2" + std::string(400, '0'));  // 1e400 / (1 - 1/2), exactly
  // beyond the documented exponent limit: refused with the place and the reason
  const fs::path far = write_pair(dir, one_state_pair("0.5", "1e10001", "0.5", "1"));
  test::Run r = test::run({far.string(), "--out", (dir / "far").string(), "-q"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("/source/reward/0/0") && Catch::Contains("exponent"));
  CHECK_FALSE(fs::exists(dir / "far"));
  fs::remove_all(dir);
}

TEST_CASE("gamma within 1e-6 of 1: the reference value iteration is skipped, and summary.json says why") {
  // a 60x4 pair once ran the reference to its 10^6-iteration cap (195 s)
  ttql::RandomPairSpec spec;
  spec.states = 60;
  spec.actions = 4;
  spec.gamma = Rational(999999, 1000000);
  spec.differ = "r";
  spec.name = "near-one";
  const fs::path dir = test::unique_dir("vi-budget");
  const fs::path pair = write_pair(dir, ttql::random_pair_document(spec));
  test::Run r = decided_and_verified(dir, pair, {"--no-rates"});
  json summary = json::parse(std::ifstream(dir / "out" / "summary.json"));
  REQUIRE(summary["skipped"].size() == 2);
  CHECK_THAT(summary["skipped"][0]["reason"].get<std::string>(), Catch::Contains("above --vi-budget 100000"));
  CHECK_FALSE(json::parse(std::ifstream(dir / "out" / "qstar-source.json")).contains("reference"));
  fs::remove_all(dir);
}

TEST_CASE("a budget below the predicted value-iteration count skips the comparison, not fails it") {
  const fs::path dir = test::unique_dir("vi-budget-small");
  const std::string hand = std::string(TTQL_SOURCE_DIR) + "/examples/hand-pair.json";
  test::Run low = test::run({hand, "--out", (dir / "low").string(), "--vi-budget", "25", "--no-rates", "--json"});
  REQUIRE(low.code == 0);  // the source needs 22 iterations, the target 30
  json summary = json::parse(low.out);
  REQUIRE(summary["skipped"].size() == 1);
  CHECK_THAT(summary["skipped"][0]["check"].get<std::string>(), Catch::Contains("target"));
  CHECK(json::parse(std::ifstream(dir / "low" / "qstar-source.json")).contains("reference"));
  CHECK(test::checker_exit(dir / "low", hand) == 0);
  CHECK(test::run({hand, "--out", (dir / "zero").string(), "--vi-budget", "0"}).code == 2);
  fs::remove_all(dir);
}

TEST_CASE("beta* giving c above 10^15: those rates results are skipped with a reason, the rest decided") {
  const fs::path dir = test::unique_dir("huge-c");
  const fs::path pair = write_pair(dir, one_state_pair("\"1/2\"", "1", "\"1/2\"", "\"1e-300\""));  // c ~ 5e299
  decided_and_verified(dir, pair, {"--rates-n", "1..3"});
  json summary = json::parse(std::ifstream(dir / "out" / "summary.json"));
  REQUIRE(summary["skipped"].size() == 1);
  CHECK_THAT(summary["skipped"][0]["check"].get<std::string>(), Catch::Contains("delta/mne(0)"));
  CHECK(fs::exists(dir / "out" / "thm3-final-c1_2.json"));  // beta* = 1 is still decided
  fs::remove_all(dir);
}

TEST_CASE("a gamma written with 300 digits: rates file names stay short, the run decides and verifies") {
  // c = gamma * beta* has the same long text; it once named a file beyond the 255-byte limit (exit 5)
  const fs::path dir = test::unique_dir("long-gamma");
  const std::string gamma = "\"0." + std::string(299, '3') + "1\"";
  const fs::path pair = write_pair(dir, one_state_pair("\"1/2\"", "1", gamma, "\"1/2\""));
  decided_and_verified(dir, pair, {"--rates-n", "1..3"});
  for (const auto& e : fs::directory_iterator(dir / "out")) CHECK(e.path().filename().string().size() < 120);
  fs::remove_all(dir);
}
