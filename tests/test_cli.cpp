// The command line end to end: bad input leaves nothing behind, results match hand oracles.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include "ttql/core/rational.hpp"
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using ttql::Rational;

namespace {

const std::string kExamples = std::string(TTQL_SOURCE_DIR) + "/examples/";
const std::string kSrcCerts = std::string(TTQL_SOURCE_DIR) + "/certs/";

using test::Run;
using test::run;
using test::slurp;
using test::write_file;

// The producer's certificates are checked by the independent checker in the same run.
using test::checker_exit;

const std::string kValid = R"({"source": {"gamma": 0.5, "reward": [[1]], "transition": [[[1]]]},
                               "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})";

// Runs on bad `text`: exit 2, the pointer in the message, and the output untouched.
void rejects(const std::string& text, const std::string& message_part, const std::string& label) {
  const test::TempDir dir("cli-reject-" + label);
  write_file(dir / "in.json", text);
  fs::create_directories(dir / "out");
  write_file(dir / "out" / "sentinel", "keep");
  Run r = run({(dir / "in.json").string(), "--out", (dir / "out").string(), "-q"});
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains(message_part));
  CHECK(r.out.empty());
  std::size_t entries = 0;
  for (auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
  CHECK(entries == 2);  // in.json and out/, no temporary left behind
  CHECK(slurp(dir / "out" / "sentinel") == "keep");
  CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
}

}  // namespace

TEST_CASE("help explains the tool and its exit codes") {
  Run r = run({"--help"});
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("Exit codes"));
  CHECK_THAT(r.out, Catch::Contains("--mode"));
}

TEST_CASE("usage errors exit 2") {
  CHECK(run({}).code == 2);
  CHECK(run({"x.json", "--mode", "fast"}).code == 2);
  CHECK(run({"x.json", "--vi-width", "0"}).code == 2);
}

TEST_CASE("bad input exits 2 with the place and the reason and writes nothing") {
  rejects(R"({"source": {"gamma": 0.5, "reward": [[1]], "transition": [[[1]]]}, "target": )", "malformed JSON", "truncated");
  rejects(kValid + "garbage", "malformed JSON", "trailing");
  rejects(R"({"source": {"gamma": 0.5, "reward": [[1]], "transition": [[[0.9]]]},
              "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})",
          "/source/transition/0/0: probabilities sum to 9/10", "sum");
  rejects(R"({"source": {"gamma": 1, "reward": [[1]], "transition": [[[1]]]},
              "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})",
          "/source/gamma: gamma = 1 is outside [0, 1)", "gamma");
  rejects(R"({"source": {"gamma": "NaN", "reward": [[1]], "transition": [[[1]]]},
              "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})",
          "/source/gamma", "nan");
  rejects(R"({"source": {"gamma": 0.5, "reward": [[1]], "transition": [[[1]]]},
              "target": {"gamma": 0.5, "reward": [[0, 1]], "transition": [[[1]]]}})",
          "/target/reward/0: state 0 has 2 choice(s) in the target but 1 in the source", "shape");
  rejects(R"({"source": {"gamma": 0.5, "gamma": 0.5, "reward": [[1]], "transition": [[[1]]]},
              "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})",
          "/source/gamma: duplicate key", "duplicate");
}

TEST_CASE("huge and missing files are refused") {
  const test::TempDir dir("cli-huge");
  write_file(dir / "big.json", std::string(2 << 20, ' ') + kValid);
  Run r = run({(dir / "big.json").string(), "--max-input-mib", "1", "--out", (dir / "out").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("more than the limit"));
  CHECK_FALSE(fs::exists(dir / "out"));
  Run m = run({(dir / "missing.json").string(), "--out", (dir / "out").string()});
  CHECK(m.code == 2);
  CHECK_THAT(m.err, Catch::Contains("missing.json: no such file"));
}

TEST_CASE("the hand pair gives the exact Delta 89/228 and is reproducible") {
  const test::TempDir dir("cli-hand");
  Run r = run({kExamples + "hand-pair.json", "--out", (dir / "a").string(), "--no-rates", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::EndsWith("verdict: pair: ALL HOLD (69 instances); paper: rates not evaluated (--no-rates)\n"));
  CHECK(checker_exit(dir / "a", kExamples + "hand-pair.json") == 0);
  json summary = json::parse(slurp(dir / "a" / "summary.json"));
  CHECK(summary["format"] == "ttql-cert/1");
  json delta = json::parse(slurp(dir / "a" / "delta.json"));
  CHECK(delta["lhs"]["lo"] == "89/228");  // |131/76 - 4/3|, hand-computed
  CHECK(delta["lhs"]["hi"] == "89/228");
  json q = json::parse(slurp(dir / "a" / "qstar-target.json"));
  CHECK(q["q"][1][1]["lo"] == "131/76");
  CHECK(q["policy"] == json::array({0, 1}));
  CHECK(q["witness"]["kind"] == "exact");
  std::size_t prop1 = 0;
  for (const auto& row : summary["instances"]) prop1 += row["theorem"] == "prop1";
  CHECK(prop1 == 32);
  // byte-for-byte reproducible
  REQUIRE(run({kExamples + "hand-pair.json", "--out", (dir / "b").string(), "--no-rates", "-q"}).code == 0);
  for (auto& e : fs::directory_iterator(dir / "a")) CHECK(slurp(e.path()) == slurp(dir / "b" / e.path().filename()));
  // --json prints the summary itself
  Run j = run({kExamples + "hand-pair.json", "--out", (dir / "c").string(), "--no-rates", "-q", "--json"});
  CHECK(json::parse(j.out) == summary);
}

TEST_CASE("the headline, counts and exit status cover the rates results too") {
  // On n = 1..5, Theorem 3's middle form fails at n = 1, 2 for every c > 0 (proofs/Theorem3.v)
  // and the proof's bound (sumw2) at n = 2, 3, for each of the pair's two c = gamma*beta*.
  const test::TempDir dir("cli-headline");
  Run r = run({kExamples + "hand-pair.json", "--out", (dir / "a").string(), "--rates-n", "1..5"});
  INFO(r.err);
  REQUIRE(r.code == 0);  // a violation is a finding
  // The pair apart from the paper: its 69 instances hold; the rates rows are the paper's, per c.
  CHECK_THAT(r.out, Catch::EndsWith("verdict: pair: ALL HOLD (69 instances); paper: rates on n = 1..5 only; paper, c = 3/5: "
                                    "VIOLATED Theorem 3 (middle form) at n = 1,2, Theorem 2's proof, bound (sumw2) at n = 2,3; "
                                    "paper, c = 261/2500: VIOLATED Theorem 3 (middle form) at n = 1,2, Theorem 2's proof, bound "
                                    "(sumw2) at n = 2,3\n"));
  CHECK_THAT(r.out, Catch::Contains("depend only on c = gamma*beta*"));
  CHECK_THAT(r.out, Catch::Contains("values at n = 1..5 (5 points) (an enclosure, not a claim)"));
  const json summary = json::parse(slurp(dir / "a" / "summary.json"));
  CHECK(summary["counts"] == json({{"holds", 109}, {"violated", 8}, {"undecided", 0}}));
  CHECK(summary["rates_n_evaluated"] == "1..5");
  for (const auto& row : summary["rates"])
    if (row["theorem"] == "thm1") CHECK(row["verdict"] == "value");
  CHECK(checker_exit(dir / "a", kExamples + "hand-pair.json") == 0);
  // --fail-on-violation is about the pair by default: the paper's findings fail a CI job only with =all.
  CHECK(run({kExamples + "hand-pair.json", "--out", (dir / "b").string(), "--rates-n", "1..5", "-q", "--fail-on-violation"})
            .code == 0);
  CHECK(run({kExamples + "hand-pair.json", "--out", (dir / "b").string(), "--rates-n", "1..5", "-q",
             "--fail-on-violation=all"})
            .code == 1);
  CHECK(run({kExamples + "omega-counterexample.json", "--out", (dir / "d").string(), "--no-rates", "-q",
             "--fail-on-violation"})
            .code == 1);
  CHECK(run({kExamples + "hand-pair.json", "--out", (dir / "b").string(), "--no-rates", "-q", "--fail-on-violation=some"})
            .code == 2);
  CHECK(run({kExamples + "hand-pair.json", "--out", (dir / "c").string(), "--no-rates", "-q", "--fail-on-violation"})
            .code == 0);
}

TEST_CASE("summary.json counts the pair apart from the paper and names what was not evaluated") {
  const test::TempDir dir("cli-coverage");
  const std::string pair_part = "Q* of the 8 corners' distinct MDPs (8), Delta, Proposition 1 (32), chains (12), steps (16)";
  for (const std::string grid : {"", "1..10"}) {
    const fs::path out = dir / (grid.empty() ? "no-rates" : "small");
    Run r = run({kExamples + "hand-pair.json", "--out", out.string(), grid.empty() ? "--no-rates" : "--rates-n=" + grid});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const json s = json::parse(slurp(out / "summary.json"));
    const json& by = s["counts_by_scope"];
    for (const char* v : {"holds", "violated", "undecided"})
      CHECK(by["pair"][v].get<int>() + by["paper"][v].get<int>() == s["counts"][v].get<int>());
    CHECK(by["pair"] == json({{"holds", 69}, {"violated", 0}, {"undecided", 0}}));  // the verdict line's 69
    const std::string audit = "Theorem 1 audit (ttql-certify audit)";
    if (grid.empty()) {
      CHECK(by["paper"] == json({{"holds", 0}, {"violated", 0}, {"undecided", 0}}));
      CHECK(s["coverage"] == json({{"evaluated", {pair_part}}, {"not_evaluated", {"rates (--no-rates)", audit}}}));
    } else {
      CHECK(by["paper"]["violated"] == 8);  // Theorem 3's middle form at n = 1, 2 and sumw2 at 2, 3, for two c
      CHECK(s["coverage"] ==
            json({{"evaluated", {pair_part, "rates for beta* 1, delta/mne(0) on n = 1..10"}},
                  {"not_evaluated", {"rates at n = 11..100,1000,10000,100000,1000000 of the default grid (--rates-n)", audit}}}));
      CHECK_THAT(r.out, Catch::Contains("verdict: pair: ALL HOLD (69 instances); paper: rates on n = 1..10 only; paper, c = 3/5"));
    }
    // The table's output names it too, just before the verdict line.
    CHECK_THAT(r.out, Catch::Contains("\ncovers: " + pair_part + (grid.empty() ? "" : "; rates for beta* 1, delta/mne(0) on n = 1..10") +
                                      "; not evaluated: "));
    CHECK(checker_exit(out, kExamples + "hand-pair.json") == 0);
  }
}

TEST_CASE("quiet (-q): stdout has the verdict line or the output's name only, stderr only warnings") {
  const test::TempDir dir("cli-quiet");
  write_file(dir / "big-reward.json", R"({"source": {"gamma": 0.5, "reward": [[2]], "transition": [[[1]]]},
                                          "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})");
  Run pair = run({(dir / "big-reward.json").string(), "--out", (dir / "p").string(), "--no-rates", "-q"});
  REQUIRE(pair.code == 0);
  // One state, one action: Q1* = 4, Q2* = 0; its 2 Q*, Delta, 32 Prop 1, 12 chain and 16 step instances hold.
  CHECK(pair.out == "verdict: pair: ALL HOLD (63 instances); paper: rates not evaluated (--no-rates)\n");
  CHECK(pair.err == "ttql-certify: warning: rewards outside [0, 1] (the paper's standing assumption, used by "
                    "Theorem 1's Hoeffding step): Theorem 1's bound is not covered for this pair\n");
  Run json_q = run({(dir / "big-reward.json").string(), "--out", (dir / "j").string(), "--no-rates", "-q", "--json"});
  REQUIRE(json_q.code == 0);
  CHECK(json::parse(json_q.out)["counts"]["holds"] == 63);  // --json is asked for, so it is printed
  Run rates = run({"rates", "--gamma-beta", "1/2", "--n", "3", "--out", (dir / "r").string(), "-q"});
  REQUIRE(rates.code == 0);
  CHECK(rates.err.empty());
  CHECK_THAT(rates.out, Catch::StartsWith("verdict: "));
  CHECK(std::count(rates.out.begin(), rates.out.end(), '\n') == 1);
  Run audit = run({"audit", kExamples + "hand-pair.json", "--runs", "2", "--n", "1", "--out", (dir / "a").string(), "-q"});
  REQUIRE(audit.code == 0);
  CHECK(audit.out == "certificate: " + (dir / "a").string() + "/thm1-audit.json\n");
  CHECK(audit.err.empty());
}

TEST_CASE("normalize: --normalize rescales rows within its tolerance, refuses the others, and says what it did") {
  const test::TempDir dir("cli-normalize");
  // Source rows: one sums to 1 + 10^-7 (rounding), one to exactly 1; the target's one row to 1 - 3 10^-7.
  const std::string near = R"({"source": {"gamma": "1/2", "reward": [[1], [0]],
                                          "transition": [[["0.5000001", "0.5"]], [[0, 1]]]},
                               "target": {"gamma": "1/2", "reward": [[1], [0]],
                                          "transition": [[[1, 0]], [["0.4999997", "0.5"]]]}})";
  write_file(dir / "near.json", near);
  Run r = run({(dir / "near.json").string(), "--out", (dir / "a").string(), "--no-rates", "--normalize", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("--normalize rescaled 2 of 4 rows; the largest |sum - 1| was 3/10000000 (tolerance 1/1000000)"));
  const json s = json::parse(slurp(dir / "a" / "summary.json"));
  CHECK(s["normalization"] == json({{"rows_rescaled", 2}, {"largest_deviation", "3/10000000"}, {"tolerance", "1/1000000"}}));
  CHECK(checker_exit(dir / "a", (dir / "near.json").string()) == 0);
  // A row summing to 1/2 is no rounding: refused (it used to be doubled), and so is 1 + 10^-7
  // under a tolerance of 10^-8; nothing is written.
  write_file(dir / "half.json", R"({"source": {"gamma": "1/2", "reward": [[1], [0]], "transition": [[["0.25", "0.25"]], [[0, 1]]]},
                                    "target": {"gamma": "1/2", "reward": [[1], [0]], "transition": [[[1, 0]], [[0, 1]]]}})");
  Run half = run({(dir / "half.json").string(), "--out", (dir / "b").string(), "--normalize"});
  CHECK(half.code == 2);
  CHECK_THAT(half.err, Catch::Contains("/source/transition/0/0: probabilities sum to 1/2, further from 1 than --normalize rescales"));
  CHECK_FALSE(fs::exists(dir / "b"));
  Run strict = run({(dir / "near.json").string(), "--out", (dir / "c").string(), "--normalize", "--normalize-tolerance", "1e-8"});
  CHECK(strict.code == 2);
  CHECK_THAT(strict.err, Catch::Contains("/source/transition/0/0: probabilities sum to 10000001/10000000"));
  CHECK_FALSE(fs::exists(dir / "c"));
  CHECK(run({(dir / "near.json").string(), "--normalize-tolerance", "1e-8"}).code == 2);  // needs --normalize
  CHECK(run({(dir / "near.json").string(), "--normalize", "--normalize-tolerance", "-1"}).code == 2);
  // The checker re-derives the record: a count off by one, a smaller deviation or a tolerance
  // below it is rejected, and a record on a run that did not normalize.
  for (const auto& [key, value] : {std::pair<std::string, json>{"rows_rescaled", 1}, {"largest_deviation", "1/10000000"},
                                   {"tolerance", "1/10000000"}}) {
    json forged = s;
    forged["normalization"][key] = value;
    write_file(dir / "a" / "summary.json", forged.dump(1));
    INFO(key);
    CHECK(checker_exit(dir / "a", (dir / "near.json").string()) == 4);
  }
  json forged = s;
  forged.erase("normalization");
  write_file(dir / "a" / "summary.json", forged.dump(1));
  CHECK(checker_exit(dir / "a", (dir / "near.json").string()) == 4);
}

TEST_CASE("a failing paper assumption is a warning on stderr and marked in the table") {
  const test::TempDir dir("cli-assumption");
  write_file(dir / "big-reward.json", R"({"source": {"gamma": 0.5, "reward": [[2]], "transition": [[[1]]]},
                                          "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})");
  Run r = run({(dir / "big-reward.json").string(), "--out", (dir / "a").string(), "--rates-n", "1..3"});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("warning: rewards outside [0, 1]"));
  CHECK_THAT(r.out, Catch::Contains("Theorem 1's right-hand side [thm1 rhs], c = "));
  CHECK_THAT(r.out, Catch::Contains("* (rewards outside [0, 1]: not covered)"));
  // The audit decides Theorem 1 too, so it says the same where the reward it reads is outside:
  // the source's here, which a transfer rule reads and Q-learning does not (nor the hand pair).
  Run audit = run({"audit", (dir / "big-reward.json").string(), "--runs", "2", "--n", "1,2", "--rule", "ttql", "--out",
                   (dir / "u").string()});
  CHECK(audit.code == 0);
  CHECK_THAT(audit.err, Catch::Contains("ttql-certify audit: warning: rewards outside [0, 1]"));
  CHECK_THAT(audit.out, Catch::Contains("* rewards outside [0, 1]"));
  Run q_learning = run({"audit", (dir / "big-reward.json").string(), "--runs", "2", "--n", "1,2", "--out", (dir / "q").string()});
  CHECK(q_learning.code == 0);
  CHECK(q_learning.err.find("warning") == std::string::npos);
  Run hand = run({"audit", kExamples + "hand-pair.json", "--runs", "2", "--n", "1", "--out", (dir / "h").string()});
  CHECK(hand.code == 0);
  CHECK(hand.err.find("warning") == std::string::npos);
  CHECK(hand.out.find("rewards outside") == std::string::npos);
}

TEST_CASE("the version flag and the wrong kind of file say what the tool expects") {
  const test::TempDir dir("cli-kinds");
  Run v = run({"--version"});
  CHECK(v.code == 0);
  CHECK(v.out == std::string("ttql-certify ") + TTQL_VERSION + "\n");
  write_file(dir / "a.npy", std::string("\x93NUMPY\x01\x00v\x00{'descr': '<f8'}", 26) + std::string(64, '\0'));
  write_file(dir / "a.csv", "s,a,s2,p\n0,0,0,1\n");
  write_file(dir / "bin.json", std::string("{\0\xff\xfe", 4));
  const std::pair<std::string, std::string> cases[] = {
      {"a.npy", "NumPy .npy"}, {"a.csv", "does not start with '{'"}, {"bin.json", "binary data"}, {".", "is a directory"}};
  for (const auto& [file, message] : cases) {
    const Run r = run({(dir / file).string(), "--out", (dir / "out").string(), "-q"});
    INFO(file << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
    CHECK(r.err.find('\0') == std::string::npos);
    CHECK(r.err.find("\xff") == std::string::npos);      // no raw bytes
    CHECK(r.err.find("9223372036854775807") == std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  write_file(dir / "typo.json", R"({"source": {"gamma": 0.5, "rewards": [[1]], "transition": [[[1]]]},
                                    "target": {"gamma": 0.5, "reward": [[0]], "transition": [[[1]]]}})");
  const Run t = run({(dir / "typo.json").string(), "--out", (dir / "out").string(), "-q"});
  CHECK(t.code == 2);
  CHECK_THAT(t.err, Catch::Contains("/source/rewards: unknown key \"rewards\" (did you mean \"reward\"?)"));
}

TEST_CASE("every subcommand answers --version, and a mistyped option or subcommand gets its nearest name") {
  const test::TempDir dir("cli-typos");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--version"}, {"rates", "--version"}, {"import", "prism", "--version"}, {"import", "storm", "--version"},
        {"import", "--version"}, {"report", "--version"}, {"coq", "--version"}, {"audit", "--version"}, {"experiment", "--version"},
        {"campaign", "--version"}}) {
    const Run v = run(args);
    INFO(args.front() << " ... " << args.back() << ": " << v.err);
    CHECK(v.code == 0);
    CHECK(v.out == std::string("ttql-certify ") + TTQL_VERSION + "\n");
  }
  const std::pair<std::vector<std::string>, std::string> typos[] = {
      {{kExamples + "hand-pair.json", "--outt", (dir / "o").string()}, "--outt (did you mean --out?)"},
      {{"rates", "--nn", "3"}, "(did you mean --n?)"},
      {{"report", "--mdpp", "x"}, "(did you mean --mdp?)"},
      {{"audit", "--outt", "x"}, "--outt (did you mean --out?)"},
      {{"experiment", "--outt", "x"}, "--outt (did you mean --out?)"},
      {{"coq", "--outt", "x"}, "--outt (did you mean --out?)"},  // before "--out is required"
      {{"import", "prism", "--outt", "x"}, "--outt (did you mean --out?)"},
      {{"import", "storm", "--outt", "x"}, "ttql-certify import storm: The following argument"},  // the alias as typed
      {{"import", "prism", "--sourse", "a.tra,a.srew"}, "--sourse (did you mean --source?)"},
      {{"import", "prizm"}, "(did you mean prism?)"},
      {{"rate"}, "rate: no such file (did you mean the subcommand rates?)"},
  };
  for (const auto& [args, message] : typos) {
    const Run r = run(args);
    INFO(args[0] << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
  }
  // The main job's options before a subcommand belong to no command that runs: refused.
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--out", (dir / "o").string(), "rates", "--gamma-beta", "1/2", "--n", "3"},
                                               {"-q", "rates", "--gamma-beta", "1/2", "--n", "3"},
                                               {kExamples + "hand-pair.json", "rates", "--gamma-beta", "1/2", "--n", "3"}}) {
    const Run r = run(args);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("is the main job's, given before 'rates'"));
  }
  const Run far = run({"--zzzzzz"});  // nothing near: no suggestion
  CHECK(far.code == 2);
  CHECK(far.err.find("did you mean") == std::string::npos);
  CHECK_FALSE(fs::exists(dir / "o"));
}

TEST_CASE("'-' means the same everywhere: standard input for inputs, standard output for one file, refused for a directory") {
  const test::TempDir dir("cli-dash");
  const std::string hand = kExamples + "hand-pair.json";
  // A directory output: --out - would be a directory named "-"; refused before any work.
  for (const std::vector<std::string>& args : {std::vector<std::string>{hand}, {"rates", "--gamma-beta", "1/2", "--n", "3"},
                                               {"audit", hand, "--runs", "1", "--n", "1"}, {"experiment", "--steps", "1"},
                                               {"coq", (dir / "d").string()}}) {
    std::vector<std::string> line = args;
    line.insert(line.end(), {"--out", "-"});
    const Run r = run(line);
    INFO(args[0] << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--out: is '-', standard output, but this command writes a directory of files"));
  }
  CHECK_FALSE(fs::exists("-"));
  // One file: import's pair goes to standard output, and nothing else does.
  write_file(dir / "m.tra", "1 1 1\n0 0 0 1\n");
  write_file(dir / "m.srew", "1 1\n0 1/2\n");
  const std::string model = (dir / "m.tra").string() + "," + (dir / "m.srew").string();
  const Run imported = run({"import", "prism", "--source", model, "--target", model, "--gamma-source", "1/2", "--gamma-target", "1/2",
                            "--name", "dash", "--out", "-"});
  INFO(imported.err);
  REQUIRE(imported.code == 0);
  const json pair = json::parse(imported.out);  // the whole of stdout is the pair file
  CHECK(pair["name"] == "dash");
  CHECK(pair["format"] == "ttql-mdp-pair/1");
  // Inputs: the experiment's configuration from standard input, as PAIR.json is.
  std::istringstream config(R"({"format": "ttql-experiment/1", "steps": 5, "seed": 1, "step_size": "analysis", "q0": "0",
      "target": {"seed": 1, "states": 3, "actions": 2, "gamma": "0.5"},
      "panels": [{"id": "a", "title": "t", "differ": "gamma", "distances": ["0.1"]}]})");
  std::streambuf* const saved = std::cin.rdbuf(config.rdbuf());
  const Run e = run({"experiment", "--config", "-", "--no-plots", "--out", (dir / "e").string(), "-q"});
  std::cin.rdbuf(saved);
  INFO(e.err);
  CHECK(e.code == 0);
  CHECK(json::parse(slurp(dir / "e" / "results.json"))["config"]["steps"] == 5);
  std::istringstream betas(R"({"gamma": "1/2", "beta": ["1", "1/2", "1/4"]})");
  std::cin.rdbuf(betas.rdbuf());
  const Run b = run({"rates", "--beta-file", "-", "--out", (dir / "b").string(), "-q"});
  std::cin.rdbuf(saved);
  INFO(b.err);
  CHECK(b.code == 0);
  CHECK(fs::exists(dir / "b" / "thm1-rhs-csequence.json"));
  const Run coq_dir = run({"coq", "-", "--out", (dir / "c").string()});
  CHECK(coq_dir.code == 2);
  CHECK_THAT(coq_dir.err, Catch::Contains("DIR '-': a run directory cannot be standard input"));
  // The report's inputs are read by name (ttql-check gets the pair file by path): '-' is refused, clearly.
  const Run mdp = run({"report", kSrcCerts + "hand-pair", "--mdp", "-"});
  CHECK(mdp.code == 2);
  CHECK_THAT(mdp.err, Catch::Contains("--mdp -: ttql-check reads the pair file by its name, so it cannot be standard input"));
  const Run rundir = run({"report", "-", "--mdp", hand});
  CHECK(rundir.code == 2);
  CHECK_THAT(rundir.err, Catch::Contains("DIR '-': a run directory cannot be standard input"));
}

TEST_CASE("the output options are declared once: every writing command has them, and refuses an empty --out") {
  const std::string hand = kExamples + "hand-pair.json";
  // Each writing command with the options it needs besides --out; main, rates and audit also
  // have --json and -q, experiment -q.
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> commands = {
      {{hand, "--no-rates"}, {"--json", "-q,--quiet"}},
      {{"rates", "--gamma-beta", "1/2", "--n", "3"}, {"--json", "-q,--quiet"}},
      {{"audit", hand, "--runs", "1", "--n", "1"}, {"--json", "-q,--quiet"}},
      {{"experiment", "--steps", "1"}, {"-q,--quiet"}},
      {{"import", "prism", "--source", "a.tra,a.srew", "--target", "b.tra,b.srew", "--gamma-source", "1/2",
        "--gamma-target", "1/2"}, {}},
      {{"report", "dir"}, {}},
      {{"coq", "dir"}, {}},
  };
  for (const auto& [args, extra] : commands) {
    std::vector<std::string> empty_out = args;
    empty_out.insert(empty_out.end(), {"--out", ""});
    const Run r = run(empty_out);
    INFO(args[0] << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--out") && Catch::Contains("is empty: give a path"));
    std::vector<std::string> help(args.begin(), args[0] == hand ? args.begin() : args.begin() + (args[0] == "import" ? 2 : 1));
    help.push_back("--help");
    const Run h = run(help);
    CHECK(h.code == 0);
    for (const std::string& option : {std::string("--out"), std::string("--force")}) CHECK_THAT(h.out, Catch::Contains(option));
    for (const std::string& option : extra) CHECK_THAT(h.out, Catch::Contains(option));
  }
}

TEST_CASE("enclosure mode on a small pair with a tie: the tie is decided exactly, as the checker decides it") {
  // The r step from P1,r1,g1 is tight (0.2 = 0.2): enclosures of width > 0 cannot decide it,
  // and the checker, which solves this pair's Q* itself, would reject "undecided" as weaker
  // (docs/certificate-spec.md, rule 5b). So the run certifies these Q* again exactly.
  const test::TempDir dir("cli-enclose");
  Run r = run({kExamples + "hand-pair.json", "--out", dir.string(), "--mode", "enclose", "--no-rates"});
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("(2x2, enclose)") && Catch::Contains("Q* again exactly"));
  CHECK(checker_exit(dir, kExamples + "hand-pair.json") == 0);
  json q = json::parse(slurp(dir / "qstar-source.json"));
  CHECK(q["witness"]["kind"] == "exact");
  CHECK(q["q"][1][0]["lo"] == "2/3");
  json step = json::parse(slurp(dir / "prop1.step-r-P1-r1-g1.json"));
  CHECK(step["verdict"] == "holds");
  CHECK(step["lhs"] == step["rhs"]);  // [1/5, 1/5] twice: the tie
}

TEST_CASE("the entrywise reading of the P distance is refuted by a hand-built pair") {
  // From state 0 the source moves uniformly to 4 rewarding absorbing states, the target
  // to 4 non-rewarding ones: Delta = gamma/(1-gamma) = 1 while the entrywise bound is 2/4.
  const test::TempDir dir("cli-entrywise");
  Run r = run({kExamples + "entrywise-counterexample.json", "--out", dir.string(), "--no-rates", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(checker_exit(dir, kExamples + "entrywise-counterexample.json") == 0);
  json delta = json::parse(slurp(dir / "delta.json"));
  CHECK(delta["lhs"]["lo"] == "1");
  json step = json::parse(slurp(dir / "prop1.step-P-P1-r1-g1-entrywise.json"));
  CHECK(step["rhs"]["lo"] == "1/2");
  CHECK(step["verdict"] == "violated");
  CHECK(json::parse(slurp(dir / "prop1.step-P-P1-r1-g1-induced.json"))["verdict"] == "holds");
  json summary = json::parse(slurp(dir / "summary.json"));
  for (const auto& row : summary["instances"])
    if (row["theorem"] == "prop1") CHECK(row["verdict"] == (row["params"]["norm"] == "entrywise" ? "violated" : "holds"));
}

TEST_CASE("Proposition 1 fails for some choices in Omega even under the induced norm") {
  // One state, one action: Q1* = 0/(1-0) = 0 and Q2* = 1/(1-0.9) = 10, so Delta = 10.
  // With gamma' = gamma_1 = 0 and r'' = r_1 = 0 the right-hand side is 1/(1-0) + 0 + 0 = 1.
  const test::TempDir dir("cli-omega");
  Run r = run({kExamples + "omega-counterexample.json", "--out", dir.string(), "--no-rates", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(checker_exit(dir, kExamples + "omega-counterexample.json") == 0);
  CHECK(json::parse(slurp(dir / "delta.json"))["lhs"]["lo"] == "10");
  json bad = json::parse(slurp(dir / "prop1-g1-g1-r1-r1-induced.json"));
  CHECK(bad["rhs"]["lo"] == "1");
  CHECK(bad["verdict"] == "violated");
  json good = json::parse(slurp(dir / "prop1-g2-g2-r2-r2-induced.json"));
  CHECK(good["rhs"]["lo"] == "19");  // 1/(1-0.9) + 0 + 0.9/(1*0.1)*1
  CHECK(good["verdict"] == "holds");
  // The proof's chains, each step at its own corner, all hold.
  json summary = json::parse(slurp(dir / "summary.json"));
  for (const auto& row : summary["instances"])
    if (row["theorem"] == "prop1.chain" || row["theorem"] == "prop1.step") CHECK(row["verdict"] == "holds");
}
