// Rule 14: Theorem 1 audit certificates (theorem "thm1.audit"): every field typed, each row's
// counts consistent, for each bound (printed, corrected) its Clopper-Pearson ends, p-value
// bracket and Holm verdict what the counts give, with binomial tails of this checker's own.
// The counts come from a simulation: --rerun repeats it.
#include "audit_stats.hpp"
#include "checker.hpp"
#include "limits.hpp"

namespace chk {
namespace {

// The p-value bracket of docs/certificate-spec.md: `end` bounds P(X >= k) from the side `side`
// (-1: below, +1: above), strictly and within a relative 10^-14, or is exactly 1 for k = 0,
// or is the floor [0, 10^-60] for a tail below 10^-60.
void check_p_end(const mpq_class& end, int side, std::uint64_t m, std::uint64_t k, const mpq_class& delta,
                 TailOracle& oracle, const std::string& ptr) {
  mpz_class ten60;
  mpz_ui_pow_ui(ten60.get_mpz_t(), 10, 60);
  const mpq_class floor_value(1, ten60), slack(1, mpz_class("100000000000000"));
  if (k == 0) {
    if (end != 1) reject(ptr, "no violations: the p-value is exactly 1");
    return;
  }
  if ((side < 0 && end == 0) || (side > 0 && end == floor_value)) {
    if (oracle.sign(m, k, delta, floor_value, ptr) >= 0) reject(ptr, "the floor bracket [0, 10^-60] is for tails below 10^-60");
    return;
  }
  const Tail t = oracle.tail(m, k, delta, ptr);
  if (oracle.sign(t, m, k, delta, end, ptr) != -side) reject(ptr, side < 0 ? "not below the p-value" : "not above the p-value");
  const mpq_class near = side < 0 ? mpq_class(end * (1 + slack)) : mpq_class(end * (1 - slack));
  if (oracle.sign(t, m, k, delta, near, ptr) != side) reject(ptr, "not within a relative 10^-14 of the p-value");
}

// One bound's part of a row: counts, Clopper-Pearson ends and p-value bracket; returns the
// counts for the family's Holm tests.
std::pair<std::uint64_t, std::uint64_t> check_bound_test(const Node& t, const std::string& tp, std::uint64_t m,
                                                         const mpq_class& delta, const mpq_class& alpha,
                                                         TailOracle& oracle) {
  expect_keys(t, tp, {"violations", "undecided", "rate", "p_value", "verdict"});
  auto count = [&](const char* k) { return index(at(t, tp, k), child(tp, k), m + 1); };
  const std::uint64_t v = count("violations"), u = count("undecided");
  if (v + u > m) reject(tp, "more violations than runs satisfying the hypothesis");
  str_at(t, tp, "verdict");
  const std::string pp = child(tp, "p_value");
  const Interval rate = interval(at(t, tp, "rate"), child(tp, "rate"), kMaxAuditDigits),
                 p = interval(at(t, tp, "p_value"), pp, kMaxAuditDigits);
  if (m == 0) {
    if (!(rate == Interval{0, 1})) reject(child(tp, "rate"), "no run satisfies the hypothesis: the rate is [0, 1]");
    if (!(p == Interval{1, 1})) reject(pp, "no run satisfies the hypothesis: the p-value is [1, 1]");
    return {v, u};
  }
  // rate.lo <= L(v): P(X >= v | rate.lo) < alpha/2 (or rate.lo = 0); rate.hi >= U(v + u).
  if (rate.lo < 0 || rate.hi > 1) reject(child(tp, "rate"), "outside [0, 1]");
  if (rate.lo > 0 &&
      !(v > 0 && oracle.sign(m, v, rate.lo, alpha / 2, child(tp, "rate")) < 0))
    reject(child(tp, "rate"), "lower end above the Clopper-Pearson lower bound");
  if (rate.hi < 1 && !(v + u < m && oracle.sign(m, v + u + 1, rate.hi, 1 - alpha / 2, child(tp, "rate")) > 0))
    reject(child(tp, "rate"), "upper end below the Clopper-Pearson upper bound");
  check_p_end(p.lo, -1, m, v + u, delta, oracle, child(pp, "lo"));
  check_p_end(p.hi, +1, m, v, delta, oracle, child(pp, "hi"));
  return {v, u};
}

// Holm's decisions for one bound (`key`) over the rows with hypothesis_holds > 0, and each
// row's verdict: violated | undecided | supported | not-refuted | no-runs.
void check_verdicts(const std::vector<Node>& rows, const char* key, const std::vector<std::uint64_t>& holds,
                    const std::vector<std::pair<std::uint64_t, std::uint64_t>>& counts, const mpq_class& delta,
                    const mpq_class& alpha, TailOracle& oracle) {
  std::vector<HolmTest> certain, possible;
  std::vector<std::size_t> family;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (holds[i] == 0) continue;
    const std::string tp = child(child("/rows", i), key);
    const auto [v, u] = counts[i];
    family.push_back(i);
    certain.push_back(HolmTest{holds[i], v, oracle.tail(holds[i], v, delta, tp), tp});
    possible.push_back(HolmTest{holds[i], v + u, oracle.tail(holds[i], v + u, delta, tp), tp});
  }
  const std::vector<bool> rejected = holm(certain, delta, alpha, oracle),
                          possibly = holm(possible, delta, alpha, oracle);
  for (std::size_t i = 0, j = 0; i < rows.size(); ++i) {
    const std::string tp = child(child("/rows", i), key);
    std::string expected = "no-runs";
    if (holds[i] > 0) {
      const std::uint64_t m = holds[i], k = counts[i].first + counts[i].second;
      // Clopper-Pearson's upper limit U(k) <= delta iff P(X >= k + 1 | delta) >= 1 - alpha/2.
      const bool supported = k < m && oracle.sign(m, k + 1, delta, 1 - alpha / 2, tp) >= 0;
      expected = rejected[j] ? "violated" : possibly[j] ? "undecided" : supported ? "supported" : "not-refuted";
      ++j;
    }
    if (str_at(at(rows[i], "", key), tp, "verdict") != expected)
      reject(child(tp, "verdict"), "the counts and Holm's correction give '" + expected + "'");
  }
}

}  // namespace

void verify_audit(const Node& doc) {
  expect_keys(doc, "",
              {"format", "tool", "input", "theorem", "params", "statement", "delta_mne_source", "rows", "rerun"});
  str_at(doc, "", "statement"), str_at(doc, "", "rerun");
  const Node& mne = at(doc, "", "delta_mne_source");  // informational doubles
  expect_keys(mne, "/delta_mne_source", {"lower", "upper"});
  for (const char* k : {"lower", "upper"})
    if (at(mne, "/delta_mne_source", k).kind != Node::number)
      reject(child("/delta_mne_source", k), "expected a number");
  const Node& params = at(doc, "", "params");
  expect_keys(params, "/params",
              {"rule", "step_size", "runs", "delta", "alpha", "seed", "run_seed", "q0", "n", "pairs", "range", "holm_family"});
  if (index(at(params, "/params", "pairs"), "/params/pairs", kMaxN) == 0) reject("/params/pairs", "at least one pair");
  if (rational(at(params, "/params", "range"), "/params/range") < 0) reject("/params/range", "a range is at least 0");
  if (str_at(params, "/params", "holm_family") != "per bound: the rows of this certificate with hypothesis_holds > 0")
    reject("/params/holm_family", "not the family of docs/certificate-spec.md");
  const std::string &rule = str_at(params, "/params", "rule"), &step = str_at(params, "/params", "step_size");
  if (rule != "q-learning" && rule != "ttql" && rule != "ttql-safe" && rule != "oracle-safe" && rule != "sampled-mnbe-safe")
    reject("/params/rule", "expected q-learning, ttql, ttql-safe, oracle-safe or sampled-mnbe-safe");
  if (step != "analysis" && step != "algorithm1" && step != "constant" && step != "rescaled-linear")
    reject("/params/step_size", "expected analysis, algorithm1, constant or rescaled-linear");
  const Node& seed = at(params, "/params", "seed");
  bool seed_ok = seed.kind == Node::number && !seed.text.empty() && seed.text.size() <= 20 &&
                 (seed.text == "0" || seed.text[0] != '0');
  for (char ch : seed.text) seed_ok = seed_ok && ch >= '0' && ch <= '9';
  if (!seed_ok || mpz_class(seed.text, 10) >= mpz_class("18446744073709551616", 10))
    reject("/params/seed", "expected an integer in [0, 2^64)");
  if (str_at(params, "/params", "run_seed") != "run r (0-based) uses xoshiro256** seeded by splitmix64(seed + r)")
    reject("/params/run_seed", "not the seeding of docs/certificate-spec.md");
  if (str_at(params, "/params", "q0") != "qstar") rational(at(params, "/params", "q0"), "/params/q0");
  const std::uint64_t runs = index(at(params, "/params", "runs"), "/params/runs", kMaxN);
  if (runs == 0) reject("/params/runs", "at least one run");
  if (runs > kMaxRuns) beyond_limit("/params/runs", "at most " + std::to_string(kMaxRuns) + " runs");
  auto probability = [&](const Node& n, const std::string& ptr) {
    const mpq_class x = rational(n, ptr, kMaxAuditDigits);
    if (x <= 0 || x >= 1) reject(ptr, "must be in (0, 1)");
    return x;
  };
  const mpq_class delta = probability(at(params, "/params", "delta"), "/params/delta"),
                  alpha = probability(at(params, "/params", "alpha"), "/params/alpha");
  const auto &ns = array(at(params, "/params", "n"), "/params/n"), &rows = array(at(doc, "", "rows"), "/rows");
  if (rows.size() != ns.size() || rows.empty()) reject("/rows", "expected one row per n of /params/n");
  if (runs * rows.size() > kMaxAuditTailWork)
    beyond_limit("/rows", "runs times rows is at most " + std::to_string(kMaxAuditTailWork));
  std::uint64_t previous = 0;
  TailOracle oracle(8);
  std::vector<std::uint64_t> holds(rows.size());
  std::vector<std::pair<std::uint64_t, std::uint64_t>> counts[2];
  const char* keys[2] = {"printed", "corrected"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child("/rows", i);
    const Node& row = rows[i];
    expect_keys(row, rp, {"n", "hypothesis_holds", "hypothesis_undecided", "printed", "corrected"});
    const std::uint64_t n = index(ns[i], child("/params/n", i), kMaxAuditN + 1);
    if (n <= previous) reject(child("/params/n", i), "n >= 1, strictly increasing");
    if (index(at(row, rp, "n"), child(rp, "n"), kMaxAuditN + 1) != (previous = n))
      reject(child(rp, "n"), "differs from /params/n");
    const std::uint64_t m = index(at(row, rp, "hypothesis_holds"), child(rp, "hypothesis_holds"), runs + 1),
                        hu = index(at(row, rp, "hypothesis_undecided"), child(rp, "hypothesis_undecided"), runs + 1);
    if (m + hu > runs) reject(rp, "more runs counted than were run");
    holds[i] = m;
    for (int b = 0; b < 2; ++b)
      counts[b].push_back(check_bound_test(at(row, rp, keys[b]), child(rp, keys[b]), m, delta, alpha, oracle));
  }
  for (int b = 0; b < 2; ++b) check_verdicts(rows, keys[b], holds, counts[b], delta, alpha, oracle);
}

}  // namespace chk
