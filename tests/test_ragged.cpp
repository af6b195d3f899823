// Per-state choice sets (issue 29, item 1): a pair whose states have different numbers of
// choices reads, certifies and checks unmodified, each short state padded with exact copies
// of its last choice (docs/input-format.md, "States with fewer choices"). Oracles: a ragged
// pair solved by hand below, and the readers' rules.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "dom_pair_reader.hpp"
#include "temp_dir.hpp"
#include "ttql/core/json_reader.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/mdp/pair_reader.hpp"
#include "ttql/sim/run.hpp"
#include "ttql/sim/simulation.hpp"

namespace fs = std::filesystem;
using ttql::Rational;

namespace {

// S = 3, A = 3: state 0 has 3 choices, state 1 two, state 2 one (absorbing); gamma 1/2 both.
// Source: V(2) = 0; Q(1,0) = 1, Q(1,1) = V(1)/2, so V(1) = 1, Q(1,1) = 1/2; Q(0,0) = V(1)/2
// = 1/2, Q(0,1) = 1/4, Q(0,2) = 1/2 + V(0)/4, so V(0) = 2/3 = Q(0,2).
// Target (rewards of states 1, 2 and row (0,2) changed): V(2) = 1/2 / (1/2) = 1; Q(1,0) = 1/2,
// Q(1,1) = 1/2 + V(1)/2, so V(1) = 1 = Q(1,1); Q(0,0) = 1/2, Q(0,1) = 1/4 + 1/2 = 3/4,
// Q(0,2) = 1/2 + (V(0)/4 + 3/4)/2 = 7/8 + V(0)/8, so V(0) = 1 = Q(0,2).
// |Q1* - Q2*| over the real choices: 0, 1/2, 1/3 | 1/2, 1/2 | 1: Delta = 1 at (2, 0).
// ||r1 - r2|| = 1, ||r1|| = 1, ||P1 - P2|| = 1/2 (induced, row (0,2)), 1/4 (entrywise).
// Padding state 1 with a copy of choice 0 instead of choice 1 would make its alias 1, not 1/2.
const std::string kRagged = R"({"format": "ttql-mdp-pair/1", "name": "ragged",
 "source": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [1, 0], [0]],
  "transition": [[{"1": 1}, {"2": 1}, {"0": 0.5, "2": 0.5}], [{"2": 1}, {"1": 1}], [[0, 0, 1]]]},
 "target": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [0, 0.5], [0.5]],
  "transition": [[{"1": 1}, {"2": 1}, {"0": 0.25, "2": 0.75}], [{"2": 1}, {"1": 1}], [{"2": 1}]]}}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(test::slurp(p)); }

// Q* of a qstar certificate as "lo" strings (exact: lo = hi), state by state.
std::vector<std::string> qstar_grid(const nlohmann::json& cert) {
  std::vector<std::string> out;
  for (const auto& row : cert.at("q"))
    for (const auto& e : row) {
      CHECK(e.at("lo") == e.at("hi"));
      out.push_back(e.at("lo").get<std::string>());
    }
  return out;
}

// The main job on `text` must exit 2 naming `pointer` and `reason`, and write nothing.
void refuses(const std::string& text, const std::string& pointer, const std::string& reason) {
  test::TempDir dir("ragged-refuse");
  write(dir / "in.json", text);
  const test::Run r = test::run({(dir / "in.json").string(), "--out", (dir / "out").string(), "--no-rates", "-q"});
  CHECK(r.code == 2);
  CHECK(r.err.find(pointer) != std::string::npos);
  CHECK(r.err.find(reason) != std::string::npos);
  CHECK(!fs::exists(dir / "out"));
  INFO(r.err);
  // The DOM oracle gives the same fault.
  try {
    ttql::parse_mdp_pair(ttql::read_json_strict(text), ttql::ParseOptions{false, "in"});
    FAIL("the DOM reader accepted it");
  } catch (const ttql::InputError& e) {
    CHECK(e.pointer == pointer);
    CHECK(e.reason.find(reason) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("a ragged pair reads padded: each alias an exact copy of its state's last choice") {
  const ttql::MdpPair p = ttql::read_mdp_pair(kRagged, ttql::ParseOptions{false, "x"});
  for (const ttql::Mdp* m : {&p.source, &p.target}) {
    REQUIRE(m->states == 3);
    REQUIRE(m->actions == 3);
    CHECK(m->ragged());
    CHECK(m->choices(0) == 3);
    CHECK(m->choices(1) == 2);
    CHECK(m->choices(2) == 1);
    CHECK(m->real_pairs() == 6);
    CHECK(m->rows.size() == 9);
    CHECK(m->reward.size() == 9);
    CHECK(m->rows[5] == m->rows[4]);  // (1, 2) copies (1, 1), not (1, 0)
    CHECK(m->reward[5] == m->reward[4]);
    CHECK(m->rows[7] == m->rows[6]);
    CHECK(m->rows[8] == m->rows[6]);
    CHECK(m->reward[8] == m->reward[6]);
    CHECK(!m->real(1, 2));
    CHECK(m->real(1, 1));
  }
  CHECK(p.source.reward[4] == 0);
  CHECK(p.target.reward[5] == Rational(1, 2));
  // The DOM oracle reads the same pair.
  const ttql::MdpPair d = ttql::parse_mdp_pair(ttql::read_json_strict(kRagged), ttql::ParseOptions{false, "x"});
  CHECK(d.source == p.source);
  CHECK(d.target == p.target);
  // A rectangular pair holds no counts, so its output is what it was.
  const ttql::MdpPair hand = ttql::read_mdp_pair(test::slurp(fs::path(TTQL_SOURCE_DIR) / "examples/hand-pair.json"), {});
  CHECK(!hand.source.ragged());
  CHECK(hand.source.choice_counts.empty());
  CHECK(hand.source.real_pairs() == hand.source.pairs());
}

TEST_CASE("a ragged pair certifies to the hand-solved Q*, Delta and Proposition 1 norms, and ttql-check accepts it") {
  test::TempDir dir("ragged-certify");
  write(dir / "ragged.json", kRagged);
  const test::Run r = test::run({(dir / "ragged.json").string(), "--out", (dir / "out").string(), "--no-rates", "-q"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const nlohmann::json qs = read_json(dir / "out/qstar-source.json"), qt = read_json(dir / "out/qstar-target.json");
  CHECK(qs.at("actions") == 3);
  CHECK(qstar_grid(qs) == std::vector<std::string>{"1/2", "1/4", "2/3", "1", "1/2", "1/2", "0", "0", "0"});
  CHECK(qstar_grid(qt) == std::vector<std::string>{"1/2", "3/4", "1", "1/2", "1", "1", "1", "1", "1"});
  // V* = max over the real choices; the policy is the smallest greedy choice, never an alias.
  CHECK(qs.at("policy") == nlohmann::json::array({2, 0, 0}));
  CHECK(qt.at("policy") == nlohmann::json::array({2, 1, 0}));
  const nlohmann::json delta = read_json(dir / "out/delta.json");
  CHECK(delta.at("lhs").at("lo") == "1");
  CHECK(delta.at("lhs").at("hi") == "1");
  CHECK(delta.at("argmax") == nlohmann::json::array({2, 0}));
  const nlohmann::json induced = read_json(dir / "out/prop1-g1-g1-r1-r1-induced.json");
  CHECK(induced.at("terms").at("reward_distance") == "1");
  CHECK(induced.at("terms").at("transition_distance") == "1/2");
  CHECK(induced.at("terms").at("reward_term") == "2");         // 1 / (1 - 1/2)
  CHECK(induced.at("terms").at("transition_term") == "1");     // (1/2) 1 / (1/2)^2 * 1/2
  CHECK(induced.at("terms").at("gamma_term") == "0");
  CHECK(induced.at("rhs").at("lo") == "3");
  const nlohmann::json entrywise = read_json(dir / "out/prop1-g1-g1-r1-r1-entrywise.json");
  CHECK(entrywise.at("terms").at("transition_distance") == "1/4");
  CHECK(test::checker_exit(dir / "out", (dir / "ragged.json").string()) == 0);

  // summary.json says the pair is ragged, and the checker re-derives it: an edited count, or
  // the member removed, is refused.
  nlohmann::json summary = read_json(dir / "out/summary.json");
  CHECK(summary.at("choices") == nlohmann::json{{"states_with_fewer", 2}, {"real_pairs", 6}, {"padded_pairs", 9}});
  const std::string honest = test::slurp(dir / "out/summary.json");
  summary["choices"]["real_pairs"] = 9;
  write(dir / "out/summary.json", summary.dump(1) + "\n");
  CHECK(test::checker_exit(dir / "out", (dir / "ragged.json").string()) != 0);
  summary.erase("choices");
  write(dir / "out/summary.json", summary.dump(1) + "\n");
  CHECK(test::checker_exit(dir / "out", (dir / "ragged.json").string()) != 0);
  write(dir / "out/summary.json", honest);

  // The same pair made rectangular by another rule (aliases copying choice 0) is another model:
  // its Q* differs at the alias (1, 2), and the directory is not a run on it.
  const std::string copies_first = R"({"format": "ttql-mdp-pair/1", "name": "ragged",
 "source": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [1, 0, 1], [0, 0, 0]],
  "transition": [[{"1": 1}, {"2": 1}, {"0": 0.5, "2": 0.5}], [{"2": 1}, {"1": 1}, {"2": 1}], [{"2": 1}, {"2": 1}, {"2": 1}]]},
 "target": {"gamma": "1/2", "reward": [[0, 0.25, 0.5], [0, 0.5, 0], [0.5, 0.5, 0.5]],
  "transition": [[{"1": 1}, {"2": 1}, {"0": 0.25, "2": 0.75}], [{"2": 1}, {"1": 1}, {"2": 1}], [{"2": 1}, {"2": 1}, {"2": 1}]]}}
)";
  write(dir / "first.json", copies_first);
  const ttql::MdpPair other = ttql::read_mdp_pair(copies_first, {});
  CHECK(!other.source.ragged());
  CHECK(!(other.source == ttql::read_mdp_pair(kRagged, {}).source));
  CHECK(test::checker_exit(dir / "out", (dir / "first.json").string()) != 0);
}

TEST_CASE("a state without choices, or a choice count the target does not share, is refused with its place") {
  refuses(replaced(replaced(kRagged, "[1, 0], [0]]", "[], [0]]"), R"([{"2": 1}, {"1": 1}], [[0, 0, 1]])",
                   R"([], [[0, 0, 1]])"),
          "/source/reward/1", "state 1 has no choices");
  refuses(replaced(replaced(kRagged, "[1, 0], [0]]", "[], [0]]"), R"([{"2": 1}, {"1": 1}], [[0, 0, 1]])",
                   R"([], [[0, 0, 1]])"),
          "/source/reward/1", "a self-loop");
  refuses(replaced(replaced(kRagged, "[0, 0.5], [0.5]]", "[0], [0.5]]"), R"([{"2": 1}, {"1": 1}], [{"2": 1}]])", R"([{"2": 1}], [{"2": 1}]])"),
          "/target/reward/1", "state 1 has 1 choice(s) in the target but 2 in the source");
  refuses(replaced(kRagged, R"([{"2": 1}, {"1": 1}], [[0, 0, 1]])", R"([{"2": 1}, {"1": 1}, {"1": 1}], [[0, 0, 1]])"),
          "/source/transition/1", "expected 2 transition rows (one per reward of the state), found 3");
}

TEST_CASE("the Coq export refuses a ragged pair before writing anything") {
  test::TempDir dir("ragged-coq");
  write(dir / "ragged.json", kRagged);
  const test::Run r = test::run({(dir / "ragged.json").string(), "--out", (dir / "out").string(), "--no-rates", "-q", "--coq"});
  CHECK(r.code == 2);
  CHECK(r.err.find("--coq: the pair's states have different numbers of choices") != std::string::npos);
  CHECK(!fs::exists(dir / "out"));
  // Nor does `ttql-certify coq` regenerate scripts for one (scripts/check-coq.sh).
  REQUIRE(test::run({(dir / "ragged.json").string(), "--out", (dir / "plain").string(), "--no-rates", "-q"}).code == 0);
  const test::Run c = test::run({"coq", (dir / "plain").string(), "--mdp", (dir / "ragged.json").string(), "--out", (dir / "coq").string()});
  CHECK(c.code == 2);
  CHECK(c.err.find("the pair's states have different numbers of choices") != std::string::npos);
  CHECK(!fs::exists(dir / "coq"));
}

TEST_CASE("runs act on the real choices only: an alias that would be greedy is never maximised over or measured") {
  const ttql::MdpPair p = ttql::read_mdp_pair(kRagged, {});
  const ttql::SimModel m = ttql::make_sim_model(p.target);
  REQUIRE(m.ragged());
  const std::vector<double> qstar = {0.5, 0.75, 1, 0.5, 1, 1, 1, 1, 1};  // the target's Q*, exact in doubles
  const ttql::QStarBounds bounds{qstar, qstar};
  std::vector<double> q = qstar;
  q[5] = 100;  // the aliases (1, 2) and (2, 1): greedy, and far from Q*, if they were counted
  q[7] = 100;
  std::vector<double> v;
  ttql::state_values(m, q, v);
  CHECK(v == std::vector<double>{1, 1, 1});
  CHECK(ttql::mnbe(m, q) == 0);
  const ttql::ErrorBounds e = ttql::mne_bounds(m, q, bounds);
  CHECK(e.lower == 0);
  CHECK(e.upper == 0);
  CHECK(ttql::mne_bounds(q, bounds).lower >= 99);  // what counting them would give
  CHECK(ttql::real_entries(m, q) == std::vector<double>{0.5, 0.75, 1, 0.5, 1, 1});
  // A run from Q_0 with those aliases is the run from Q_0 without them, step for step; after
  // the first update every alias holds its copied choice's value.
  ttql::RunConfig c;
  c.steps = 30;
  c.q0 = q;
  c.q_source = &qstar;
  c.rule = ttql::TargetRule::mnbe_safe;
  const std::vector<ttql::StepRecord> with_aliases = ttql::run_ttql(m, bounds, c, 0);
  c.q0 = qstar;
  const std::vector<ttql::StepRecord> without = ttql::run_ttql(m, bounds, c, 0);
  REQUIRE(with_aliases.size() == without.size());
  for (std::size_t n = 0; n < without.size(); ++n) {
    CHECK(with_aliases[n].error.lower == without[n].error.lower);
    CHECK(with_aliases[n].error.upper == without[n].error.upper);
    CHECK(with_aliases[n].mnbe == without[n].mnbe);
    CHECK(with_aliases[n].transferred == without[n].transferred);
  }
  CHECK(with_aliases[0].error.upper == 0);

  // Q-learning as written out here, on the source from (about) its Q*: at each step one draw
  // per real (s, a) in index order, the real entries updated (step 1/n), V and E_n over the
  // real choices (k = 3, 2, 1). Every row but (0, 2) is deterministic and stays at Q*, so E_n
  // is |Q_n(0, 2) - Q_0(0, 2)|: drawing for an alias too would shift the stream it draws from.
  const ttql::SimModel sm = ttql::make_sim_model(p.source);
  const std::size_t k[3] = {3, 2, 1};
  const std::vector<double> start = {0.5, 0.25, 2.0 / 3, 1, 0.5, 0.5, 0, 0, 0};
  ttql::RunConfig plain;
  plain.steps = 40;
  plain.q0 = start;
  const std::vector<ttql::StepRecord> records = ttql::run_ttql(sm, ttql::QStarBounds{start, start}, plain);
  std::vector<double> real_start;
  for (std::size_t s = 0; s < 3; ++s)
    for (std::size_t a = 0; a < k[s]; ++a) real_start.push_back(start[s * 3 + a]);
  ttql::Rng rng(plain.seed);
  std::vector<double> x = start;
  for (std::size_t n = 0; n <= plain.steps; ++n) {
    std::vector<double> real_x, v(3, -1e300);
    for (std::size_t s = 0; s < 3; ++s)
      for (std::size_t a = 0; a < k[s]; ++a) real_x.push_back(x[s * 3 + a]), v[s] = std::max(v[s], x[s * 3 + a]);
    const ttql::ErrorBounds en = ttql::mne_bounds(real_x, ttql::QStarBounds{real_start, real_start});
    CHECK(records[n].error.lower == en.lower);
    CHECK(records[n].error.upper == en.upper);
    if (n == plain.steps) break;
    std::uint32_t next[9] = {};
    for (std::size_t s = 0; s < 3; ++s)
      for (std::size_t a = 0; a < k[s]; ++a) next[s * 3 + a] = sm.sample(s * 3 + a, rng);
    const double alpha = 1.0 / static_cast<double>(n + 1);
    for (std::size_t s = 0; s < 3; ++s)
      for (std::size_t a = 0; a < k[s]; ++a)
        x[s * 3 + a] = (1 - alpha) * x[s * 3 + a] + alpha * (sm.reward[s * 3 + a] + sm.gamma * v[next[s * 3 + a]]);
  }
  CHECK(records[plain.steps].error.upper > 0);
}

TEST_CASE("a Theorem 1 audit of a ragged pair is re-simulated by ttql-check --rerun to the same counts") {
  test::TempDir dir("ragged-audit");
  write(dir / "ragged.json", kRagged);
  for (const char* rule : {"q-learning", "ttql"}) {
    const fs::path out = dir / rule;
    const test::Run r = test::run({"audit", (dir / "ragged.json").string(), "--runs", "4", "--n", "1,3,8", "--rule", rule,
                                   "--out", out.string(), "-q"});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const std::string cmd = std::string(TTQL_CHECK_BINARY) + " '" + out.string() + "' --mdp '" + (dir / "ragged.json").string() +
                            "' --rerun > /dev/null 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  }
}

TEST_CASE("the corrected Theorem 1 of a ragged pair counts its 6 real (s, a) pairs, not the 9 padded ones") {
  // The union bound runs over the entries learned; an alias is a copy of its state's last
  // choice, not a further random entry (docs/input-format.md, "States with fewer choices").
  test::TempDir dir("ragged-pairs");
  write(dir / "ragged.json", kRagged);
  const std::string pair = (dir / "ragged.json").string();
  REQUIRE(test::run({"audit", pair, "--runs", "2", "--n", "1,3", "--out", (dir / "audit").string(), "-q"}).code == 0);
  nlohmann::json audit = read_json(dir / "audit" / "thm1-audit.json");
  CHECK(audit.at("params").at("pairs") == 6);
  const std::string rerun = std::string(TTQL_CHECK_BINARY) + " '" + (dir / "audit").string() + "' --mdp '" + pair + "' --rerun > /dev/null 2>&1";
  REQUIRE(std::system(rerun.c_str()) == 0);
  audit["params"]["pairs"] = 9;
  write(dir / "audit" / "thm1-audit.json", audit.dump(1) + "\n");
  CHECK(std::system(rerun.c_str()) != 0);

  const fs::path out = dir / "out";
  REQUIRE(test::run({pair, "--out", out.string(), "--rates-n", "1..3", "-q"}).code != 2);
  REQUIRE(test::checker_exit(out, pair) == 0);
  int corrected = 0;
  for (const auto& f : fs::directory_iterator(out)) {
    if (f.path().filename().string().rfind("thm1-corrected", 0) != 0) continue;
    nlohmann::json cert = read_json(f.path());
    CHECK(cert.at("params").at("pairs") == 6);
    cert["params"]["pairs"] = 9;
    write(f.path(), cert.dump(1) + "\n");
    ++corrected;
  }
  REQUIRE(corrected > 0);
  CHECK(test::checker_exit(out, pair) != 0);
}

TEST_CASE("a PRISM model whose absorbing state has one choice imports as a ragged pair and certifies exactly") {
  // States 0 and 1 have two choices, state 2 (absorbing) one; state rewards r = (1, 2, 0) in
  // the source, (1, 2, 1) in the target; gamma 1/2. Source: V(2) = 0, V(1) = 2 + V(0)/2,
  // V(0) = 1 + V(1)/2, so V(0) = 8/3, V(1) = 10/3; Q(0,1) = 1 + V(0)/4 = 5/3, Q(1,0) = 2.
  // Target: V(2) = 2; V(0) = 8/3, V(1) = 10/3 again; Q(0,1) = 1 + (V(0) + 2)/4 = 13/6,
  // Q(1,0) = 2 + 1 = 3. Delta = 2, at (2, 0).
  test::TempDir dir("ragged-prism");
  const std::string tra = "3 5 6\n0 0 1 1\n0 1 0 0.5\n0 1 2 0.5\n1 0 2 1\n1 1 0 1\n2 0 2 1\n";
  write(dir / "s.tra", tra);
  write(dir / "t.tra", tra);
  write(dir / "s.srew", "3 2\n0 1\n1 2\n");
  write(dir / "t.srew", "3 3\n0 1\n1 2\n2 1\n");
  auto import = [&](const std::string& target_tra, const fs::path& out) {
    return test::run({"import", "prism", "--source", (dir / "s.tra").string() + "," + (dir / "s.srew").string(), "--target",
                      (dir / target_tra).string() + "," + (dir / "t.srew").string(), "--gamma-source", "1/2", "--gamma-target",
                      "1/2", "--name", "absorbing", "--out", out.string()});
  };
  const test::Run r = import("t.tra", dir / "pair.json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const nlohmann::json pair = read_json(dir / "pair.json");
  CHECK(pair.at("source").at("reward") == nlohmann::json::parse("[[1, 1], [2, 2], [0]]"));
  CHECK(pair.at("target").at("reward") == nlohmann::json::parse("[[1, 1], [2, 2], [1]]"));
  CHECK(pair.at("source").at("transition").at(2).size() == 1);
  const test::Run c = test::run({(dir / "pair.json").string(), "--out", (dir / "out").string(), "--no-rates", "-q"});
  INFO(c.err);
  REQUIRE(c.code == 0);
  CHECK(qstar_grid(read_json(dir / "out/qstar-source.json")) == std::vector<std::string>{"8/3", "5/3", "2", "10/3", "0", "0"});
  CHECK(qstar_grid(read_json(dir / "out/qstar-target.json")) == std::vector<std::string>{"8/3", "13/6", "3", "10/3", "2", "2"});
  const nlohmann::json delta = read_json(dir / "out/delta.json");
  CHECK(delta.at("lhs").at("lo") == "2");
  CHECK(delta.at("argmax") == nlohmann::json::array({2, 0}));
  CHECK(test::checker_exit(dir / "out", (dir / "pair.json").string()) == 0);

  // The same model in Storm's spelling (format hint, no counts, header-less state rewards)
  // imports to the same MDPs.
  write(dir / "storm.tra", "mdp\n" + tra.substr(tra.find('\n') + 1));
  write(dir / "s.state.rew", "0 1\n1 2\n");
  write(dir / "t.state.rew", "0 1\n1 2\n2 1\n");
  const test::Run storm = test::run({"import", "storm", "--source", (dir / "storm.tra").string() + "," + (dir / "s.state.rew").string(),
                                     "--target", (dir / "storm.tra").string() + "," + (dir / "t.state.rew").string(), "--gamma-source",
                                     "1/2", "--gamma-target", "1/2", "--name", "absorbing", "--out", (dir / "storm.json").string()});
  INFO(storm.err);
  REQUIRE(storm.code == 0);
  const nlohmann::json storm_pair = read_json(dir / "storm.json");
  CHECK(storm_pair.at("source") == pair.at("source"));
  CHECK(storm_pair.at("target") == pair.at("target"));

  // A target whose state 2 has two choices does not share the source's choice sets.
  write(dir / "t2.tra", "3 6 7\n0 0 1 1\n0 1 0 0.5\n0 1 2 0.5\n1 0 2 1\n1 1 0 1\n2 0 2 1\n2 1 0 1\n");
  const test::Run bad = import("t2.tra", dir / "bad.json");
  CHECK(bad.code == 2);
  CHECK(bad.err.find("t2.tra:7") != std::string::npos);
  CHECK(bad.err.find("state 2 has 2 choice(s) here but 1 in") != std::string::npos);
  CHECK(!fs::exists(dir / "bad.json"));
}
