// `ttql-certify import prism` from the outside: a hand-solved pair certified end to end, exact
// decimals, --normalize, and every bad-input rule (exit 2, FILE:LINE in the message, nothing
// written).
#include <stdlib.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include "ttql/core/rational.hpp"
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/mdp/mdp.hpp"
#include "dom_pair_reader.hpp"

namespace fs = std::filesystem;
using test::Run;
using ttql::Rational;
using test::run;

namespace {

// A fresh directory of its own for each test.
fs::path fresh_dir() {
  std::string tmpl = (fs::temp_directory_path() / "ttql-prism-test-XXXXXX").string();
  REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
  return tmpl;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The hand-solved pair of docs/input-format.md's PRISM section. Source, gamma = 1/2:
// V(0) = 1 + V(0)/2 = 2, V(1) = 1/2 + (V(0) + V(1))/4 = 4/3. Target, gamma = 3/5, with the
// same model written in Java's spellings (".5", "1.", "5e-1") and a fraction reward:
// V(0) = 1/(1 - 3/5) = 5/2, V(1) = 1/2 + 3/10 (5/2 + V(1)) = 25/14.
const char* kSourceTra =
    "# Transitions (MDP)\n"
    "2 4 5\n"
    "0 0 0 1 stay\n"
    "0 1 1 1 go\n"
    "1 0 1 1 stay\n"
    "1 1 0 0.5 go\n"
    "1 1 1 0.5 go\n";
const char* kSourceSrew = "# Reward structure \"r\"\n# State rewards\n2 2\n0 1\n1 0.5\n";
const char* kTargetTra = "2 4 5\n0 0 0 1\n\n0 1 1 1.\n1 0 1 1\n1 1 0 .5\n1 1 1 5e-1\n";
const char* kTargetSrew = "2 2\n0 1\n1 1/2\n";

struct Fixture {
  fs::path dir = fresh_dir();
  fs::path out = dir / "pair.json";
  Fixture() {
    write(dir / "s.tra", kSourceTra);
    write(dir / "s.srew", kSourceSrew);
    write(dir / "t.tra", kTargetTra);
    write(dir / "t.srew", kTargetSrew);
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  // import prism with this directory's files; `changes` replaces an option's value or adds a flag.
  Run import(const std::string& source_tra = "s.tra", const std::string& source_srew = "s.srew",
             const std::vector<std::pair<std::string, std::string>>& changes = {}) const {
    std::vector<std::string> args = {"import", "prism", "--source", path(source_tra) + "," + path(source_srew), "--target",
                                     path("t.tra") + "," + path("t.srew"), "--gamma-source", "1/2", "--gamma-target",
                                     "0.6", "--out", out.string()};
    for (const auto& [option, value] : changes) {
      auto it = std::find(args.begin(), args.end(), option);
      if (it != args.end()) *(it + 1) = value;
      else if (value.empty()) args.push_back(option);
      else args.insert(args.end(), {option, value});
    }
    return run(args);
  }
  // Replaces the source .tra and expects exit 2, `where` and `why` in the message, and no output.
  void rejects_tra(const std::string& tra, const std::string& where, const std::string& why) const {
    write(dir / "bad.tra", tra);
    expect_rejected(import("bad.tra"), "bad.tra" + where + ": ", why);
  }
  void rejects_srew(const std::string& srew, const std::string& where, const std::string& why) const {
    write(dir / "bad.srew", srew);
    expect_rejected(import("s.tra", "bad.srew"), "bad.srew" + where + ": ", why);
  }
  void expect_rejected(const Run& r, const std::string& where, const std::string& why) const {
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(where) != std::string::npos);
    CHECK(r.err.find(why) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  }
  ttql::MdpPair pair() const {
    return ttql::parse_mdp_pair(ttql::read_json_strict(read(out)), ttql::ParseOptions{false, "pair"});
  }
};

std::vector<std::vector<std::string>> qstar(const fs::path& certs, const std::string& mdp) {
  std::ifstream in(certs / ("qstar-" + mdp + ".json"));
  const auto cert = nlohmann::json::parse(in);
  std::vector<std::vector<std::string>> q;
  for (const auto& row : cert["q"]) {
    q.emplace_back();
    for (const auto& cell : row) {
      CHECK(cell["lo"] == cell["hi"]);  // exact
      q.back().push_back(cell["lo"].get<std::string>());
    }
  }
  return q;
}

}  // namespace

TEST_CASE("import prism: a hand-solved pair comes out with the hand-computed Q*") {
  const Fixture f;
  const Run r = f.import("s.tra", "s.srew", {{"--name", "prism-hand"}});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const fs::path certs = f.dir / "certs";
  const Run c = run({f.out.string(), "--out", certs.string(), "--no-rates", "-q"});
  INFO(c.err);
  REQUIRE(c.code == 0);
  // Q(s, a) = r(s) + gamma sum_s' P(s'|s,a) V(s'), from the values above.
  using Q = std::vector<std::vector<std::string>>;
  CHECK(qstar(certs, "source") == Q{{"2", "5/3"}, {"7/6", "4/3"}});
  CHECK(qstar(certs, "target") == Q{{"5/2", "29/14"}, {"11/7", "25/14"}});
  CHECK(f.pair().name == "prism-hand");
}

TEST_CASE("import prism: decimals are exact, so 0.1 + 0.2 + 0.7 is a row") {
  const Fixture f;
  write(f.dir / "t.tra", "3 3 5\n0 0 0 0.1\n0 0 1 0.2\n0 0 2 0.7\n1 0 1 1\n2 0 2 1\n");
  write(f.dir / "t.srew", "3 1\n2 1e-3\n");
  write(f.dir / "s.tra", "3 3 3\n0 0 0 1\n1 0 1 1\n2 0 2 1\n");
  write(f.dir / "s.srew", "3 0\n");
  const Run r = f.import();
  INFO(r.err);
  REQUIRE(r.code == 0);
  const ttql::MdpPair p = f.pair();
  REQUIRE(p.target.rows[0].size() == 3);
  CHECK(p.target.rows[0][0].probability == Rational(1, 10));
  CHECK(p.target.rows[0][2].probability == Rational(7, 10));
  CHECK(p.target.reward[2] == Rational(1, 1000));
  CHECK(p.source.reward[0] == 0);
}

TEST_CASE("import prism: --normalize divides a row by its exact sum, without it the row is rejected") {
  const Fixture f;
  write(f.dir / "t.tra", "2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.3\n1 1 1 0.6\n");
  f.expect_rejected(f.import(), f.path("t.tra") + ":5: ", "probabilities sum to 9/10, not exactly 1 (see --normalize)");
  // 9/10 is 10^-1 from 1: beyond the default tolerance, refused; within --normalize-tolerance 1/5.
  f.expect_rejected(f.import("s.tra", "s.srew", {{"--normalize", ""}}), f.path("t.tra") + ":5: ",
                    "further from 1 than --normalize rescales");
  const Run r = f.import("s.tra", "s.srew", {{"--normalize", ""}, {"--normalize-tolerance", "1/5"}});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const ttql::MdpPair p = f.pair();
  CHECK(p.target.rows[3][0].probability == Rational(1, 3));
  CHECK(p.target.rows[3][1].probability == Rational(2, 3));
  CHECK(read(f.out).find("\"1/3\"") != std::string::npos);
  // A row of zeros has no sum to divide by.
  write(f.dir / "t.tra", "2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0\n1 1 1 0.0\n");
  fs::remove(f.out);
  f.expect_rejected(f.import("s.tra", "s.srew", {{"--normalize", ""}}), f.path("t.tra") + ":5: ", "cannot be normalized");
}

TEST_CASE("import prism: every .tra rule rejects with FILE:LINE and writes nothing") {
  const Fixture f;
  f.rejects_tra("2 5\n0 0 0 1\n", ":1", "\"states choices transitions\" (3 numbers), found 2 fields");
  f.rejects_tra("2 x 5\n", ":1", "header field 'x' is not a non-negative integer");
  f.rejects_tra("# only a comment\n\n", "", "no header line");
  f.rejects_tra("0 0 0\n", ":1", "at least one state");
  f.rejects_tra("2 4 6\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n", ":1", "declares 6 transitions, the file has 5");
  f.rejects_tra("2 5 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n", ":1", "declares 5 choices, the file has 4");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.4\n", ":5", "sum to 9/10, not exactly 1");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 2 1\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n", ":3", "state 2 is out of range [0, 2)");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n2 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n", ":4", "state 2 is out of range [0, 2)");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 4 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n", ":3", "choice 4 is out of range [0, 4)");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 0 0.5\n", ":6", "the transition 1 1 0 is given twice");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 -0.5\n1 1 1 1.5\n", ":5", "negative probability -1/2");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 NaN\n1 1 1 0.5\n", ":5", "probability 'NaN' is not an exact rational");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 [0.4,0.6]\n1 1 1 0.5\n", ":5", "is not an exact rational");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0\n1 1 1 0.5\n", ":5", "\"s choice s' p [action]\", found 3 fields");
  f.rejects_tra("2 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5 go\n1 1 1 0.5 went\n", ":6", "labelled 'go' on line 5 and 'went' here");
  f.rejects_tra("3 4 4\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 1 1\n", ":1", "state 2 has no transitions (a deadlock)");
  f.rejects_tra("2 3 3\n0 0 0 1\n1 0 1 1\n1 2 1 1\n", ":4", "state 1 has choice 2 but no choice 1");
  // A huge declared state count is refused, not allocated.
  f.rejects_tra("1000000000000000 4 5\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n", ":1", "state 2 has no transitions");
}

TEST_CASE("import prism: every .srew rule rejects with FILE:LINE and writes nothing") {
  const Fixture f;
  f.rejects_srew("2 2 2\n0 1\n", ":1", "\"states nonzeros\" (2 numbers), found 3 fields");
  f.rejects_srew("3 1\n0 1\n", ":1", "declares 3 states, but");
  f.rejects_srew("2 3\n0 1\n1 1\n", ":1", "declares 3 rewards, the file has 2");
  f.rejects_srew("2 2\n0 1\n0 2\n", ":3", "state 0 already has a reward on line 2");
  f.rejects_srew("2 1\n2 1\n", ":2", "state 2 is out of range [0, 2)");
  f.rejects_srew("2 1\n0 1e99999\n", ":2", "reward '1e99999' is not an exact rational");
  f.rejects_srew("2 1\n0 1 2\n", ":2", "\"s r\", found 3 fields");
  f.rejects_srew("", "", "no header line");
}

TEST_CASE("import prism: the pair's rules, the options and the files") {
  const Fixture f;
  write(f.dir / "s3.tra", "3 3 3\n0 0 0 1\n1 0 1 1\n2 0 2 1\n");
  write(f.dir / "s3.srew", "3 0\n");
  f.expect_rejected(f.import("s3.tra", "s3.srew"), f.path("t.tra") + ": ", "has 2 states, but");
  write(f.dir / "t.tra", "2 4 5\n0 0 0 1\n0 1 1 1 went\n1 0 1 1\n1 1 0 0.5\n1 1 1 0.5\n");
  f.expect_rejected(f.import(), f.path("t.tra") + ":3: ", "labelled 'went' here but 'go' in");
  write(f.dir / "t.tra", kTargetTra);
  f.expect_rejected(f.import("missing.tra"), f.path("missing.tra") + ": ", "no such file");
  f.expect_rejected(f.import("s.tra", "missing.srew"), f.path("missing.srew") + ": ", "no such file");
  f.expect_rejected(run({"import", "prism", "--source", f.path("s.tra"), "--target", f.path("t.tra") + "," + f.path("t.srew"),
                         "--gamma-source", "0.5", "--gamma-target", "0.5", "--out", f.out.string()}),
                    "--source must be TRA,SREW", "");
  for (const std::string& source : {"-," + f.path("s.srew"), f.path("s.tra") + ",-"})
    f.expect_rejected(run({"import", "prism", "--source", source, "--target", f.path("t.tra") + "," + f.path("t.srew"),
                           "--gamma-source", "0.5", "--gamma-target", "0.5", "--out", f.out.string()}),
                      "--source: '-' (standard input) cannot be one of the files", "");
  f.expect_rejected(f.import("s.tra", "s.srew", {{"--gamma-source", "1"}}), "--gamma-source must be an exact rational in [0, 1)", "");
  f.expect_rejected(f.import("s.tra", "s.srew", {{"--name", ".hidden"}}), "--name: ", "must be 1-100 characters");
  f.expect_rejected(f.import("s.tra", "s.srew", {{"--name", "a\"b\\\n"}}), "--name: ", "must be 1-100 characters");
  CHECK(run({"import"}).code == 2);
  CHECK(run({"import", "prism"}).code == 2);
  const Run help = run({"import", "prism", "--help"});
  CHECK(help.code == 0);
  CHECK(help.out.find("states choices transitions") != std::string::npos);
}

TEST_CASE("import prism: a failed import leaves an existing OUT as it was, an unwritable OUT is exit 2") {
  const Fixture f;
  write(f.out, "old");
  write(f.dir / "bad.tra", "2 5\n");
  CHECK(f.import("bad.tra").code == 2);
  CHECK(read(f.out) == "old");
  // "old" is the user's file: replaced only with --force (docs/design.md, the output rule).
  CHECK(f.import().code == 2);
  CHECK(read(f.out) == "old");
  REQUIRE(f.import("s.tra", "s.srew", {{"--force", ""}}).code == 0);
  CHECK(read(f.out) != "old");
  const Run r = run({"import", "prism", "--source", f.path("s.tra") + "," + f.path("s.srew"), "--target",
                     f.path("t.tra") + "," + f.path("t.srew"), "--gamma-source", "0.5", "--gamma-target", "0.5", "--out",
                     (f.dir / "no-such-dir" / "pair.json").string()});
  CHECK(r.code == 2);
  CHECK(r.err.find("no-such-dir") != std::string::npos);
}

// Storm's explicit input files (storm --explicit): the same hand pair as kSourceTra and
// kTargetTra, with Storm's format hint, without PRISM's counts, and header-less state rewards.
TEST_CASE("import storm: Storm's .tra and .state.rew give the same pair as PRISM's files") {
  const Fixture f;
  REQUIRE(f.import().code == 0);
  const std::string prism = read(f.out);
  fs::remove(f.out);
  write(f.dir / "s.tra", "mdp\n0 0 0 1 stay\n0 1 1 1 go\n1 0 1 1 stay\n1 1 0 0.5 go\n1 1 1 0.5 go\n");
  write(f.dir / "s.state.rew", "0 1\n1 0.5\n");
  write(f.dir / "t.tra", "0 0 0 1\n0 1 1 1.\n1 0 1 1\n1 1 0 .5\n1 1 1 5e-1\n");  // no hint at all
  write(f.dir / "t.srew", "0 1\n1 1/2\n");  // a Storm file named .srew reads as PRISM's: refused
  f.expect_rejected(f.import("s.tra", "s.state.rew"), "t.srew:1: ", "declares 0 states, but");
  write(f.dir / "t.rew", "0 1\n1 1/2\n");  // neither name: the .tra's format (Storm's)
  const Run storm = run({"import", "storm", "--source", f.path("s.tra") + "," + f.path("s.state.rew"), "--target",
                         f.path("t.tra") + "," + f.path("t.rew"), "--gamma-source", "1/2", "--gamma-target", "0.6",
                         "--out", f.out.string()});
  INFO(storm.err);
  REQUIRE(storm.code == 0);
  CHECK(read(f.out) == prism);
}

TEST_CASE("import storm: transition rewards add their expectation, in PRISM's .trew and Storm's .trans.rew") {
  const Fixture f;
  // State 1's choice 1 goes to 0 and 1 w.p. 1/2 each: r(1, 1) = 1/2 + (1/2) 2 + (1/2) 4 = 7/2;
  // r(0, 1) = 1 + 1 * 3/10 = 13/10. The other rewards are the state rewards.
  write(f.dir / "s.trew", "2 4 3\n1 1 0 2\n1 1 1 4\n0 1 1 0.3\n");
  write(f.dir / "s.trans.rew", "mdp\n1 1 0 2\n1 1 1 4\n0 1 1 .3\n");
  for (const char* trew : {"s.trew", "s.trans.rew"}) {
    INFO(trew);
    fs::remove(f.out);
    const Run r = f.import("s.tra", std::string("s.srew,") + f.path(trew));
    INFO(r.err);
    REQUIRE(r.code == 0);
    const ttql::MdpPair p = f.pair();
    CHECK(p.source.reward[0] == Rational(1));
    CHECK(p.source.reward[1] == Rational(13, 10));
    CHECK(p.source.reward[2] == Rational(1, 2));
    CHECK(p.source.reward[3] == Rational(7, 2));
    CHECK(p.target.reward[3] == Rational(1, 2));
  }
  // Without state rewards (TRA,,TREW): r(1, 1) = 3, r(0, 1) = 3/10, the others 0.
  fs::remove(f.out);
  const Run no_state_rewards = run({"import", "storm", "--source", f.path("s.tra") + ",," + f.path("s.trew"), "--target",
                                    f.path("t.tra") + "," + f.path("t.srew"), "--gamma-source", "1/2", "--gamma-target",
                                    "0.6", "--out", f.out.string()});
  INFO(no_state_rewards.err);
  REQUIRE(no_state_rewards.code == 0);
  CHECK(f.pair().source.reward[3] == Rational(3));
  CHECK(f.pair().source.reward[1] == Rational(3, 10));
  CHECK(f.pair().source.reward[0] == Rational(0));
}

TEST_CASE("import storm: every rule of Storm's files and of transition rewards rejects with FILE:LINE and writes nothing") {
  const Fixture f;
  f.rejects_tra("dtmc\n0 0 1\n", ":1", "format hint 'dtmc' is not \"mdp\" (a Markov chain); this reads MDPs");
  f.rejects_tra("// Exported by storm\n@type: MDP\n@nr_states\n2\n", ":2", "Storm's DRN format, which is not read: export PRISM's explicit files instead");
  f.rejects_tra("mdp\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 2 0.5\n", ":1", "state 2 has no transitions");
  f.rejects_tra("mdp\n", "", "the file has no transitions");
  f.rejects_tra("mdp\n0 0 0 1\n0 1 1 1\n1 0 1 1\n1 1 0 0.5\n1 1 0 0.5\n", ":6", "the transition 1 1 0 is given twice");
  auto rejects_trew = [&f](const std::string& name, const std::string& text, const std::string& where, const std::string& why) {
    write(f.dir / name, text);
    f.expect_rejected(f.import("s.tra", "s.srew," + f.path(name)), name + where + ": ", why);
  };
  rejects_trew("bad.trans.rew", "mdp\n1 0 0 2\n", ":2", "a reward for the transition 1 0 0, which the model does not have");
  rejects_trew("bad.trans.rew", "1 1 0 2\n1 1 0 3\n", ":2", "already has a reward on line 1");
  rejects_trew("bad.trans.rew", "ctmc\n1 1 0 2\n", ":1", "format hint 'ctmc' is not \"mdp\"");
  rejects_trew("bad.trans.rew", "1 1 0\n", ":1", "\"s choice s' r\", found 3 fields");
  rejects_trew("bad.trans.rew", "1 1 0 x\n", ":1", "reward 'x' is not an exact rational");
  rejects_trew("bad.trew", "2 5 1\n1 1 0 2\n", ":1", "declares 2 states and 5 choices, the model has 2 and 4");
  rejects_trew("bad.trew", "2 4 2\n1 1 0 2\n", ":1", "declares 2 transition rewards, the file has 1");
  rejects_trew("bad.trew", "1 1 0 2\n", ":1", "\"states choices transitions\" (3 numbers), found 4 fields");
  f.expect_rejected(f.import("s.tra", "s.srew," + f.path("missing.trew")), f.path("missing.trew") + ": ", "no such file");
  // One file in two roles (found by a red-team review: a .tra read as its own rewards, P^2).
  f.expect_rejected(f.import("s.tra", "s.srew," + f.path("s.tra")), f.path("s.tra") + ": ", "is the same file as");
  fs::create_hard_link(f.dir / "s.srew", f.dir / "link.srew");
  f.expect_rejected(f.import("s.tra", "s.srew," + f.path("link.srew")), f.path("link.srew") + ": ", "is the same file as");
  f.expect_rejected(run({"import", "storm", "--source", f.path("s.tra") + ",,", "--target", f.path("t.tra") + "," + f.path("t.srew"),
                         "--gamma-source", "0.5", "--gamma-target", "0.5", "--out", f.out.string()}),
                    "--source must be TRA,SREW or TRA,SREW,TREW", "");
}
