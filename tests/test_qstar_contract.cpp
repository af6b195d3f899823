// The producer's side of the checker's re-decision (docs/certificate-spec.md, rules 5b, 8b, 8c):
// every Q* meets the precision contract or the run falls back to exact mode, and a small pair
// whose enclosures leave an instance undecided is decided exactly, so that the checker, which
// solves such pairs itself, accepts the run. Oracles are exact: ties built by hand.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/solve/qstar.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_pair(const fs::path& dir, const std::string& gamma, const std::string& r1, const std::string& r2) {
  const fs::path p = dir / "pair.json";
  std::ofstream(p) << R"({"format": "ttql-mdp-pair/1", "name": "tie",
 "source": {"gamma": ")" << gamma << R"(", "reward": )" << r1 << R"(, "transition": [[[0.5, 0.5], [0.1, 0.9]], [[0.3, 0.7], [1, 0]]]},
 "target": {"gamma": ")" << gamma << R"(", "reward": )" << r2 << R"(, "transition": [[[0.5, 0.5], [0.1, 0.9]], [[0.3, 0.7], [1, 0]]]}})";
  return p;
}

nlohmann::json read(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("the precision contract is min(2^-20 ||r|| / (1 - gamma), 2^-36 ||r|| / (1 - gamma)^2), exactly", "[contract]") {
  ttql::Mdp m;
  m.states = 1, m.actions = 2, m.gamma = ttql::Rational(3, 4);
  m.reward = {ttql::Rational(-5), ttql::Rational(2)};
  CHECK(ttql::qstar_radius_contract(m) == ttql::Rational(5 * 16) / ttql::Rational(std::int64_t{1} << 36));
  m.gamma = ttql::Rational(1) - ttql::Rational(1, std::int64_t{1} << 20);  // near 1 the first term is the smaller
  CHECK(ttql::qstar_radius_contract(m) == ttql::Rational(5));
}

TEST_CASE("a tie that enclosures cannot decide is decided exactly, and the checker agrees", "[contract]") {
  // Every reward 1/10 lower: Delta = (1/10)/(1 - gamma), exactly the r step's bound.
  const fs::path dir = test::unique_dir("tie");
  const fs::path pair = write_pair(dir, "0.9", "[[1, 0.2], [0.3, 0.7]]", "[[0.9, 0.1], [0.2, 0.6]]");
  const auto r = test::run({pair.string(), "--out", (dir / "out").string(), "--mode", "enclose", "--no-rates"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("Q* again exactly") != std::string::npos);
  const auto summary = read(dir / "out" / "summary.json");
  CHECK(summary["counts"]["undecided"] == 0);
  CHECK(read(dir / "out" / "qstar-source.json")["witness"]["kind"] == "exact");
  const auto step = read(dir / "out" / "prop1.step-r-P1-r1-g1.json");
  CHECK(step["verdict"] == "holds");
  CHECK(step["lhs"]["hi"] == step["rhs"]["lo"]);  // the tie itself
  CHECK(test::checker_exit(dir / "out", pair.string()) == 0);
  fs::remove_all(dir);
}

TEST_CASE("doubles that cannot meet the contract fall back to exact mode, or the run refuses", "[contract]") {
  const fs::path dir = test::unique_dir("contract");
  // gamma = 1 - 10^-17 is 1 as a double: the double proposer fails, q_hat = 0 is far too wide.
  const fs::path small = write_pair(dir, "0.99999999999999999", "[[1, 0.2], [0.3, 0.7]]", "[[0.9, 0.1], [0.2, 0.6]]");
  const auto ok = test::run({small.string(), "--out", (dir / "small").string(), "--mode", "enclose", "--no-rates", "-q"});
  INFO(ok.err);
  REQUIRE(ok.code == 0);
  CHECK(read(dir / "small" / "qstar-target.json")["method"] == "exact");
  CHECK(test::checker_exit(dir / "small", small.string()) == 0);

  const fs::path big = dir / "big.json";
  REQUIRE(std::system((std::string(TTQL_GEN_PAIR_BINARY) + " --states 1200 --actions 2 --successors 3 --gamma 0.99999999999999999 --differ r --out '" +
                       big.string() + "'").c_str()) == 0);
  const auto refused = test::run({big.string(), "--out", (dir / "big").string(), "--no-rates", "-q"});
  CHECK(refused.code == 2);
  CHECK(refused.err.find("precision contract") != std::string::npos);
  CHECK(refused.err.find("exact mode, the fallback, refuses this MDP") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "big"));
  fs::remove_all(dir);
}

TEST_CASE("rule 8c's reach is the same in both tools: a 51-digit reward is within it, 1100-digit ones are not", "[contract]") {
  // The same tie as above (every reward 1/10 lower). Within the reach the producer decides it
  // exactly; beyond it, it stays undecided and the checker, which then does not solve Q*
  // itself, accepts that. A mismatch of the two reaches would make the checker reject.
  const fs::path dir = test::unique_dir("reach");
  const std::string tail = "0000000000000000000000001";  // 25 digits
  const fs::path within = write_pair(dir, "0.9", "[[1, \"0.2" + tail + "\"], [0.3, 0.7]]", "[[0.9, \"0.1" + tail + "\"], [0.2, 0.6]]");
  auto r = test::run({within.string(), "--out", (dir / "within").string(), "--mode", "enclose", "--no-rates"});
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(r.err.find("Q* again exactly") != std::string::npos);
  CHECK(test::checker_exit(dir / "within", within.string()) == 0);

  const std::string far = "\"0.3" + std::string(1099, '0') + "1\"", far2 = "\"0.2" + std::string(1099, '0') + "1\"";
  const fs::path beyond = write_pair(dir, "0.9", "[[1, " + far + "], [" + far + ", 0.7]]", "[[0.9, " + far2 + "], [" + far2 + ", 0.6]]");
  r = test::run({beyond.string(), "--out", (dir / "beyond").string(), "--mode", "enclose", "--no-rates"});
  INFO(r.err);
  CHECK(r.code == 3);  // the tie stays undecided
  CHECK(r.err.find("Q* again exactly") == std::string::npos);
  CHECK(test::checker_exit(dir / "beyond", beyond.string()) == 0);
  fs::remove_all(dir);
}

TEST_CASE("1 - gamma = 10^-30: a rounded witness wider than the contract gives way to the exact one", "[contract]") {
  // A 20-digit rounding has radius about 1e-20 |Q*| / (1 - gamma): far beyond the contract here.
  const fs::path dir = test::unique_dir("rounded");
  const fs::path pair = write_pair(dir, "0." + std::string(30, '9'), "[[1, 0.2], [0.3, 0.7]]", "[[0.9, 0.1], [0.2, 0.7]]");
  const auto r = test::run({pair.string(), "--out", (dir / "out").string(), "--witness", "rounded", "--no-rates", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(read(dir / "out" / "qstar-source.json")["witness"]["kind"] == "exact");
  CHECK(test::checker_exit(dir / "out", pair.string()) == 0);
  fs::remove_all(dir);
}
