// `ttql-certify experiment` and `ttql-certify audit` from the outside: outputs, bad input
// (exit 2, a message naming the place, nothing written), and the Theorem 1 findings.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kExamples = std::string(TTQL_SOURCE_DIR) + "/examples/";

using test::Run;
using test::run;


nlohmann::json load(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
}  // namespace

TEST_CASE("experiment writes a CSV per curve, the table and results.json") {
  const test::TempDir dir_tmp("runs-experiment");
  const fs::path dir = dir_tmp / "out", cfg = dir_tmp / "config.json";
  write(cfg, R"({"format": "ttql-experiment/1", "steps": 50, "seed": 3,
                 "target": {"seed": 2, "states": 6, "actions": 3, "gamma": "0.8"},
                 "panels": [{"id": "a", "differ": "r", "distances": ["0.01", "0.2"]},
                            {"id": "d", "differ": "all", "distances": ["0.3"], "rules": ["ttql", "ttql-safe"]}]})");
  const Run r = run({"experiment", "--config", cfg.string(), "--out", dir.string(), "--no-plots"});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("Q-learning") != std::string::npos);
  const auto res = load(dir / "results.json");
  // Q-learning with 1/n and rescaled-linear steps; in (a) 2 sources x (4 rules + Q-learning from
  // Q_source); in (d) 1 source x (the 2 rules named by their old names + Q-learning from Q_source).
  REQUIRE(res["curves"].size() == 2 + 2 * 5 + 3);
  CHECK(res["config"]["seed"] == 3);
  std::set<std::string> d_rules;
  for (const auto& c : res["curves"]) {
    if (c["panel"] == "d" && c["kind"] == "rule") d_rules.insert(c["rule"].get<std::string>());
    std::ifstream csv(dir / c["csv"].get<std::string>());
    std::string line;
    int lines = 0;
    std::getline(csv, line);
    CHECK(line == "step,mean,lo,hi,mean_error_lower,runs_transferred,runs_beta_above_1");
    while (std::getline(csv, line)) ++lines;
    CHECK(lines == 51);  // steps 0..50
  }
  CHECK(d_rules == std::set<std::string>{"no-safe", "mnbe-safe"});  // "ttql", "ttql-safe": the old names
  // runs.csv: one line per (curve, run) with the transfers and those with beta > 1.
  std::ifstream runs(dir / "runs.csv");
  std::string header;
  std::getline(runs, header);
  CHECK(header.find("transfers,beta_above_1,beta_maybe_above_1") != std::string::npos);
  // Same config and seed: the same curves, byte for byte.
  const test::TempDir again_tmp("runs-experiment-again");
  const fs::path again = again_tmp / "out";
  REQUIRE(run({"experiment", "--config", cfg.string(), "--out", again.string(), "--no-plots", "-q"}).code == 0);
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream a(e.path()), b(again / e.path().filename());
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    CHECK(sa.str() == sb.str());
  }
}

TEST_CASE("experiment draws one SVG per panel with gnuplot") {
  const test::TempDir dir_tmp("runs-experiment-plots");
  const fs::path dir = dir_tmp / "out", cfg = dir_tmp / "plots.json";
  write(cfg, R"({"format": "ttql-experiment/1", "steps": 30,
                 "target": {"seed": 2, "states": 5, "actions": 2, "gamma": "0.5"},
                 "panels": [{"id": "a", "differ": "gamma", "distances": ["0.1"]},
                            {"id": "b", "differ": "r", "distances": ["0.1"]}]})");
  const Run r = run({"experiment", "--config", cfg.string(), "--out", dir.string(), "-q"});
  REQUIRE(r.code == 0);
  for (const char* svg : {"fig1a.svg", "fig1a-no-safe.svg", "fig1a-oracle-safe.svg", "fig1b-mnbe-safe.svg",
                          "fig1b-sampled-mnbe-safe.svg", "fig1b-q-from-source.svg", "delta-sweep.svg"}) {
    std::ifstream in(dir / svg);
    std::stringstream text;
    text << in.rdbuf();
    INFO(svg);
    CHECK(text.str().find("<svg") != std::string::npos);
    CHECK(text.str().find("Q-learning") != std::string::npos);
  }
  // figure1.gp is written beside the .dat files it plots, so the figures can be redrawn.
  std::ifstream gp(dir / "figure1.gp");
  std::stringstream script;
  script << gp.rdbuf();
  std::size_t files = 0;
  for (std::size_t at = 0; (at = script.str().find("'", at)) != std::string::npos;) {
    const std::size_t end = script.str().find("'", at + 1);
    const std::string name = script.str().substr(at + 1, end - at - 1);
    at = end + 1;
    if (name.size() < 4 || name.substr(name.size() - 4) != ".dat") continue;
    ++files;
    INFO(name);
    CHECK(fs::exists(dir / name));
  }
  CHECK(files > 10);
  // The legends round Delta as the table does.
  std::istringstream table(r.out);
  for (std::string line; std::getline(table, line);) {
    if (line.rfind("a ", 0) != 0 || line.find("no-safe") == std::string::npos) continue;
    std::istringstream fields(line.substr(line.find("no-safe") + 7));
    std::string delta;
    fields >> delta;
    CHECK(script.str().find("no-safe, Delta=" + delta + "\"") != std::string::npos);
  }
}

TEST_CASE("experiment draws the figures of a one-step run and of errors that are exactly 0") {
  // Once broken: with N = 1 the x range [1:1] was empty and gnuplot failed (exit 2).
  const test::TempDir dir_tmp("runs-experiment-tiny");
  const fs::path dir = dir_tmp / "out", cfg = dir_tmp / "tiny.json";
  write(cfg, R"({"format": "ttql-experiment/1", "steps": 1,
                 "target": {"seed": 2, "states": 1, "actions": 1, "gamma": "0"},
                 "panels": [{"id": "a", "differ": "r", "distances": ["0", "1"]}]})");
  const Run r = run({"experiment", "--config", cfg.string(), "--out", dir.string(), "-q", "--seeds", "2"});
  REQUIRE(r.code == 0);
  CHECK(fs::exists(dir / "fig1a-oracle-safe.svg"));
  CHECK(fs::exists(dir / "delta-sweep.svg"));
  // Once broken: generator seed 16 gives this one-state target a reward exact in binary, so
  // Q_1 = r = Q* and every E_n (n >= 1) is exactly 0, which a log axis cannot show.
  const fs::path zero = dir_tmp / "zero";
  write(cfg, R"({"format": "ttql-experiment/1", "steps": 3,
                 "target": {"seed": 16, "states": 1, "actions": 1, "gamma": "0"},
                 "panels": [{"id": "a", "differ": "r", "distances": ["0"]}]})");
  REQUIRE(run({"experiment", "--config", cfg.string(), "--out", zero.string(), "-q"}).code == 0);
  CHECK(load(zero / "results.json")["curves"][0]["final_error"]["mean"] == 0);
  CHECK(fs::exists(zero / "fig1a-no-safe.svg"));
}

TEST_CASE("experiment --targets --seeds: means with 95% t-bands over targets") {
  const test::TempDir dir_tmp("runs-experiment-many");
  const fs::path dir = dir_tmp / "out", cfg = dir_tmp / "many.json";
  write(cfg, R"({"format": "ttql-experiment/1", "steps": 40,
                 "target": {"seed": 5, "states": 5, "actions": 2, "gamma": "0.7"},
                 "panels": [{"id": "a", "differ": "all", "distances": ["0.2"]}]})");
  const Run r = run({"experiment", "--config", cfg.string(), "--out", dir.string(), "--no-plots", "--targets", "3", "--seeds", "2"});
  REQUIRE(r.code == 0);
  CHECK(r.err.find("target 3/3 (generator seed 7)") != std::string::npos);  // progress on stderr
  const auto res = load(dir / "results.json");
  CHECK(res["config"]["targets"] == 3);
  CHECK(res["config"]["seeds"] == 2);
  CHECK(res["bands"]["units"] == "per-target means over the seeds");
  // Q-learning's band at step 0 is empty (E_0 = max Q* varies over targets, but not over seeds)
  // only if the targets agree; in general lo < mean < hi wherever the units differ.
  std::ifstream csv(dir / "curve-a-M4-all-d-0-2-no-safe.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0, strict = 0;
  std::size_t beta_above_1 = 0;  // over the updates from Q_0 .. Q_{N-1}
  while (std::getline(csv, line)) {
    double v[7];
    std::istringstream f(line);
    for (double& x : v) {
      std::string cell;
      std::getline(f, cell, ',');
      x = std::stod(cell);
    }
    CHECK(v[2] <= v[1]);
    CHECK(v[1] <= v[3]);
    strict += v[2] < v[1] && v[1] < v[3];
    if (v[0] < 40) beta_above_1 += static_cast<std::size_t>(v[6]);
    ++rows;
  }
  CHECK(rows == 41);
  CHECK(strict == 41);  // three different targets: never a zero-width band
  // runs.csv: 3 targets x 2 seeds per curve; its per-run counts of transfers with beta > 1 add
  // up to the per-step column of the curve's CSV.
  std::ifstream runs(dir / "runs.csv");
  int lines = 0;
  std::size_t run_beta_above_1 = 0;
  while (std::getline(runs, line)) {
    lines += line.find("M4 (all, d=0.2) oracle-safe") != std::string::npos;
    if (line.find("M4 (all, d=0.2) no-safe") == std::string::npos) continue;
    // ...,transfers,beta_above_1,beta_maybe_above_1
    const std::size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    run_beta_above_1 += std::stoul(line.substr(before + 1, last - before - 1));
  }
  CHECK(lines == 6);
  CHECK(run_beta_above_1 > 0);  // a fixed far source: beta_n > 1 once E_n < Delta
  CHECK(run_beta_above_1 < 6 * 40);  // but not at the first step, where E_0 is large
  CHECK(beta_above_1 == run_beta_above_1);
}

TEST_CASE("experiment config errors name the place and write nothing") {
  const test::TempDir dir_tmp("runs-experiment-bad");
  const fs::path dir = dir_tmp / "out", cfg = dir_tmp / "bad.json";
  const std::pair<std::string, std::string> cases[] = {
      {R"({"format": "ttql-experiment/2", "panels": []})", "/format"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "r", "distances": ["1.5"]}]})", "/panels/0/distances/0"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "q", "distances": ["0.1"]}]})", "/panels/0/differ"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "r", "distances": [0.1], "colour": 1}]})", "/panels/0/colour"},
      {R"({"format": "ttql-experiment/1", "steps": 0, "panels": [{"id": "a", "differ": "r", "distances": [0.1]}]})", "/steps"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "r", "distances": [0.1]}],)", "/"},
      {R"({"format": "ttql-experiment/1", "targets": 0, "panels": [{"id": "a", "differ": "r", "distances": [0.1]}]})", "/targets"},
      {R"({"format": "ttql-experiment/1", "seeds": 1001, "panels": [{"id": "a", "differ": "r", "distances": [0.1]}]})", "/seeds"},
      {R"({"format": "ttql-experiment/1", "seeds": 2.5, "panels": [{"id": "a", "differ": "r", "distances": [0.1]}]})", "/seeds"},
      {R"({"format": "ttql-experiment/1", "baselines": ["q-from-target"], "panels": [{"id": "a", "differ": "r", "distances": [0.1]}]})",
       "/baselines/0"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "r", "distances": [0.1], "rules": ["sarsa"]}]})",
       "/panels/0/rules/0"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "r", "distances": [0.1], "rules": ["q-learning"]}]})",
       "/panels/0/rules/0"},
      {R"({"format": "ttql-experiment/1", "panels": [{"id": "a", "differ": "r", "distances": [0.1], "rules": ["ttql", "no-safe"]}]})",
       "/panels/0/rules/1"},
  };
  for (const auto& [text, where] : cases) {
    write(cfg, text);
    const Run r = run({"experiment", "--config", cfg.string(), "--out", dir.string(), "--no-plots", "-q"});
    CHECK(r.code == 2);
    CHECK(r.err.find("at " + where) != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
  }
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--targets", "0"}, {"--targets", "1001"}, {"--targets", "many"}, {"--seeds", "0"}, {"--seeds", "-3"}}) {
    std::vector<std::string> a{"experiment", "--out", dir.string(), "--no-plots", "-q"};
    a.insert(a.end(), args.begin(), args.end());
    const Run r = run(a);
    INFO(args[0] << " " << args[1]);
    CHECK(r.code == 2);
    CHECK(r.err.find(args[0]) != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
  }
}

TEST_CASE("audit writes a re-runnable certificate and rejects bad parameters") {
  const test::TempDir dir_tmp("runs-audit");
  const fs::path dir = dir_tmp / "out";
  const Run r = run({"audit", kExamples + "hand-pair.json", "--runs", "40", "--n", "1,2,10,100", "--out", dir.string(), "-q"});
  REQUIRE(r.code == 0);
  const auto cert = load(dir / "thm1-audit.json");
  CHECK(cert["theorem"] == "thm1.audit");
  CHECK(cert["params"]["runs"] == 40);
  CHECK(cert["params"]["seed"] == 1);
  REQUIRE(cert["rows"].size() == 4);
  for (const auto& row : cert["rows"]) {
    CHECK(row["hypothesis_holds"] == 40);  // Q-learning: beta = 1
    // 0 of 40: p-value 1 exactly; the upper confidence limit 1 - (1/40)^(1/40) = 0.088 exceeds
    // delta = 1/20, so no violation is found but none is excluded either.
    for (const char* bound : {"printed", "corrected"}) {
      CHECK(row[bound]["violations"] == 0);
      CHECK(row[bound]["p_value"]["lo"] == "1");
      CHECK(row[bound]["verdict"] == "not-refuted");
    }
  }
  for (const auto& [args, message] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{{{"--delta", "1"}, "--delta"},
                                                                     {{"--runs", "0"}, "--runs"},
                                                                     {{"--rule", "sarsa"}, "rule"},
                                                                     {{"--q0", "NaN"}, "--q0"},
                                                                     {{"--step-size", "linear"}, "rescaled-linear"}}) {
    const test::TempDir bad_tmp("runs-audit-bad");
    const fs::path bad = bad_tmp / "out";
    std::vector<std::string> a{"audit", kExamples + "hand-pair.json", "--out", bad.string(), "-q"};
    a.insert(a.end(), args.begin(), args.end());
    const Run b = run(a);
    CHECK(b.code == 2);
    CHECK(b.err.find(message) != std::string::npos);
    CHECK_FALSE(fs::exists(bad));
  }
}

TEST_CASE("audit finds Theorem 1 violated for TTQL with an exact source on the coin-flip MDP") {
  // Q_source = Q*: beta_n = 0, so the claimed bound is E_1/n + sqrt(ln(20)/(2n)); the error is
  // the largest of 2400 independent averages of +-gamma/(1-gamma)/2 = +-4.5, far above it.
  const test::TempDir dir_tmp("runs-search");
  const fs::path dir = dir_tmp / "out";
  const Run r = run({"audit", "--search", "--runs", "5", "--out", dir.string(), "-q"});
  REQUIRE(r.code == 0);
  const auto cert = load(dir / "thm1-audit-9_10-zero-ttql.json");
  for (const auto& row : cert["rows"]) {
    CHECK(row["hypothesis_holds"] == 5);
    CHECK(row["printed"]["violations"] == 5);
    // p = (1/20)^5 = 1/3200000 <= alpha / 5 = 1/100: Holm rejects all five rows.
    CHECK(row["printed"]["p_value"]["hi"] == "3125000000000001/10000000000000000000000");
    CHECK(row["printed"]["verdict"] == "violated");
    CHECK(row["corrected"]["violations"] == 0);  // the corrected bound's noise term is 9 sqrt(ln(2 * 2500 * 20) ...)
  }
  CHECK(cert["params"]["pairs"] == 2500);
  CHECK(cert["params"]["range"] == "9");  // gamma (r_max - r_min) / (1 - gamma) = 0.9 / 0.1
  const auto ql = load(dir / "thm1-audit-9_10-zero-q-learning.json");
  for (const auto& row : ql["rows"]) CHECK(row["printed"]["violations"] == 0);
}

TEST_CASE("audit takes the new rule names and writes the names its certificates always had") {
  const test::TempDir dir_tmp("runs-audit-names");
  for (const auto& [rule, written] : std::vector<std::pair<std::string, std::string>>{
           {"no-safe", "ttql"}, {"ttql", "ttql"}, {"mnbe-safe", "ttql-safe"}, {"oracle-safe", "oracle-safe"}}) {
    const fs::path dir = dir_tmp / rule;
    const Run r = run({"audit", kExamples + "hand-pair.json", "--runs", "4", "--n", "1,5", "--rule", rule, "--out", dir.string(), "-q"});
    INFO(rule);
    REQUIRE(r.code == 0);
    const auto cert = load(dir / "thm1-audit.json");
    CHECK(cert["params"]["rule"] == written);
    CHECK(cert["rerun"].get<std::string>().find("--rule " + written + " ") != std::string::npos);
    if (rule == "oracle-safe")  // Theorem 4's condition keeps beta <= 1: the hypothesis holds in every run
      for (const auto& row : cert["rows"]) CHECK(row["hypothesis_holds"] == 4);
  }
}
