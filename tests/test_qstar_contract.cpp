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

TEST_CASE("the precision contract is 2^-20 ||r|| / (1 - gamma), exactly", "[contract]") {
  ttql::Mdp m;
  m.states = 1, m.actions = 2, m.gamma = ttql::Rational(3, 4);
  m.reward = {ttql::Rational(-5), ttql::Rational(2)};
  ttql::Rational expected(5 * 4);
  expected /= ttql::Rational(1 << 20);
  CHECK(ttql::qstar_radius_contract(m) == expected);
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
