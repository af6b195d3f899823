// ttql-gen-pair --successors K: sparse rows, exact, deterministic, readable and certifiable.
#include <catch2/catch.hpp>

#include <sstream>
#include <sys/wait.h>

#include "cli_support.hpp"
#include "temp_dir.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/mdp/random_mdp.hpp"

using namespace ttql;

namespace {

RandomPairSpec sparse_spec(const std::string& differ, std::size_t k, std::uint64_t seed = 5) {
  RandomPairSpec spec;
  spec.seed = seed;
  spec.states = 40;
  spec.actions = 3;
  spec.differ = differ;
  spec.distance = Rational(1, 20);
  spec.name = "sparse";
  spec.successors = k;
  return spec;
}

std::string written(const RandomPairSpec& spec) {
  std::ostringstream out;
  write_random_pair(out, spec);
  return out.str();
}

MdpPair read_back(const RandomPairSpec& spec) { return read_mdp_pair(written(spec), ParseOptions{false, "x"}); }

// Every row: exactly k successors, strictly increasing (so distinct), each at least 10^-4,
// summing to exactly 1 (summed here again, not only by the reader).
void check_rows(const Mdp& m, std::size_t k) {
  REQUIRE(m.rows.size() == m.pairs());
  for (const auto& row : m.rows) {
    REQUIRE(row.size() == k);
    Rational sum = 0;
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j) CHECK(row[j - 1].next < row[j].next);
      CHECK(row[j].next < m.states);
      CHECK(row[j].probability.value() >= Rational(1, 10000));
      sum += row[j].probability.value();
    }
    CHECK(sum == 1);
  }
}

}  // namespace

TEST_CASE("sparse rows have K distinct successors summing to exactly 1") {
  for (std::size_t k : {1, 2, 8, 40}) {
    const MdpPair p = read_back(sparse_spec("P", k));
    check_rows(p.source, k);
    check_rows(p.target, k);
  }
}

TEST_CASE("the sparse source differs from the target as documented") {
  const Rational d(1, 20);
  SECTION("gamma") {
    const MdpPair p = read_back(sparse_spec("gamma", 8));
    CHECK(p.source.gamma == p.target.gamma - d);
    CHECK(p.source.reward == p.target.reward);
    for (std::size_t i = 0; i < p.source.rows.size(); ++i)
      for (std::size_t j = 0; j < 8; ++j) CHECK(p.source.rows[i][j].probability == p.target.rows[i][j].probability);
  }
  SECTION("r: each reward moved by d, clamped to [0, 1]") {
    const MdpPair p = read_back(sparse_spec("r", 8));
    std::size_t moved_up = 0, moved_down = 0;
    for (std::size_t i = 0; i < p.source.reward.size(); ++i) {
      const Rational& r = p.target.reward[i];
      const Rational& s = p.source.reward[i];
      const bool up = s == (r + d > 1 ? Rational(1) : Rational(r + d));
      const bool down = s == (r - d < 0 ? Rational(0) : Rational(r - d));
      CHECK((up || down));
      moved_up += up && s > r;
      moved_down += down && s < r;
    }
    CHECK(moved_up > 20);  // a fair coin over 120 rewards
    CHECK(moved_down > 20);
  }
  SECTION("P: the same support, each probability within d of the target's") {
    const MdpPair p = read_back(sparse_spec("P", 8));
    std::size_t changed = 0;
    for (std::size_t i = 0; i < p.source.rows.size(); ++i)
      for (std::size_t j = 0; j < 8; ++j) {
        CHECK(p.source.rows[i][j].next == p.target.rows[i][j].next);
        const Rational gap = p.source.rows[i][j].probability.value() - p.target.rows[i][j].probability.value();
        CHECK(abs(gap) <= d);
        changed += gap != 0;
      }
    CHECK(changed > 100);
  }
  SECTION("all: the three at once, and the target is the same for every differ") {
    const MdpPair all = read_back(sparse_spec("all", 8));
    CHECK(all.source.gamma == all.target.gamma - d);
    CHECK(all.target == read_back(sparse_spec("gamma", 8)).target);
    check_rows(all.source, 8);
  }
}

TEST_CASE("sparse pairs are deterministic in the seed") {
  const std::string a = written(sparse_spec("all", 8, 11));
  CHECK(a == written(sparse_spec("all", 8, 11)));
  CHECK(a != written(sparse_spec("all", 8, 12)));
}

TEST_CASE("a distance that is no short decimal still gives exact rows") {
  RandomPairSpec spec = sparse_spec("all", 4);
  spec.distance = Rational(1, 3);
  spec.gamma = Rational(9, 10);
  const MdpPair p = read_back(spec);
  check_rows(p.source, 4);
  CHECK(p.source.gamma == Rational(9, 10) - Rational(1, 3));
}

TEST_CASE("dense output is unchanged and bad sparse requests are refused") {
  RandomPairSpec dense = sparse_spec("P", 0);
  CHECK(written(dense) == random_pair_document(dense));
  CHECK_THROWS_AS(written(sparse_spec("P", 41)), std::invalid_argument);  // K > S
  RandomPairSpec too_many = sparse_spec("P", kMaxSuccessors + 1);
  too_many.states = kMaxSuccessors + 10;
  CHECK_THROWS_AS(written(too_many), std::invalid_argument);
}

TEST_CASE("a generated sparse pair is certified end to end and checked") {
  const test::TempDir dir("sparse-e2e");
  const std::string pair = (dir / "pair.json").string();
  const std::string gen = std::string(TTQL_GEN_PAIR_BINARY) + " --states 30 --actions 3 --successors 4 --differ all --seed 9 --out '" + pair + "'";
  REQUIRE(std::system(gen.c_str()) == 0);
  test::Run r = test::run({pair, "--out", (dir / "certs").string(), "--no-rates", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("verdict: pair: ALL HOLD"));
  const std::string check = std::string(TTQL_CHECK_BINARY) + " '" + (dir / "certs").string() + "' --mdp '" + pair + "' > /dev/null 2>&1";
  const int status = std::system(check.c_str());
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
}

TEST_CASE("ttql-gen-pair refuses sparse and dense requests it cannot honour") {
  const test::TempDir dir("sparse-cli");
  auto exit_code = [&](const std::string& args) {
    const std::string cmd = std::string(TTQL_GEN_PAIR_BINARY) + " " + args + " --out '" + (dir / "x.json").string() + "' 2> /dev/null";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(exit_code("--states 5 --successors 6") == 2);
  CHECK(exit_code("--states 200000") == 2);  // dense rows of 2e5 entries
  CHECK(exit_code("--states 5 --successors 0") == 2);
  CHECK_FALSE(std::filesystem::exists(dir / "x.json"));
  CHECK(exit_code("--states 5 --actions 2 --successors 5") == 0);
  CHECK(std::filesystem::exists(dir / "x.json"));
}
