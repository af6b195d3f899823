// Rule 14: Theorem 1 audit certificates (theorem "thm1.audit"): every field typed, each row's
// counts consistent, its verdict and Clopper-Pearson ends what the counts give, with binomial
// tails of this checker's own. The counts come from a simulation: --rerun repeats it.
#include <mpfr.h>

#include "checker.hpp"
#include "limits.hpp"

namespace chk {
namespace {

// The sign of P(X >= k) - bound, X ~ Binomial(m, p), 0 < p < 1, 1 <= k <= m, from MPFR
// enclosures of the tail: t_k = C(m,k) p^k q^(m-k), t_{j+1} = t_j (m-j) p / ((j+1) q), all
// positive, lower ends rounded down; at 256 bits, then (at most `retries` times per
// certificate: near ties are made on purpose) 2048 and 16384. A tie is beyond the limit.
int tail_sign(std::uint64_t m, std::uint64_t k, const mpq_class& p, const mpq_class& bound, const std::string& ptr,
              int& retries) {
  const mpfr_rnd_t dir[2] = {MPFR_RNDD, MPFR_RNDU};
  const mpq_class q = 1 - p;
  mpz_class binomial;
  mpz_bin_uiui(binomial.get_mpz_t(), m, k);
  for (mpfr_prec_t bits = 256; bits <= 16384 && bits * m <= (std::uint64_t{1} << 26) && (bits == 256 || retries-- > 0);
       bits *= 8) {
    mpfr_t t[2], s[2], pe[2], qe[2], x;
    mpfr_init2(x, bits);
    for (int e = 0; e < 2; ++e)
      mpfr_inits2(bits, t[e], s[e], pe[e], qe[e], nullptr), mpfr_set_q(pe[e], p.get_mpq_t(), dir[e]),
          mpfr_set_q(qe[e], q.get_mpq_t(), dir[e]);
    for (int e = 0; e < 2; ++e) {
      mpfr_set_z(t[e], binomial.get_mpz_t(), dir[e]);
      mpfr_pow_ui(x, pe[e], k, dir[e]), mpfr_mul(t[e], t[e], x, dir[e]);
      mpfr_pow_ui(x, qe[e], m - k, dir[e]), mpfr_mul(t[e], t[e], x, dir[e]);
      mpfr_set(s[e], t[e], dir[e]);
      for (std::uint64_t j = k; j < m; ++j) {
        mpfr_mul_ui(t[e], t[e], m - j, dir[e]), mpfr_div_ui(t[e], t[e], j + 1, dir[e]);
        mpfr_mul(t[e], t[e], pe[e], dir[e]),
            mpfr_div(t[e], t[e], qe[1 - e], dir[e]);  // the lower end divides by q's upper
        mpfr_add(s[e], s[e], t[e], dir[e]);
      }
    }
    const int sign = mpfr_cmp_q(s[1], bound.get_mpq_t()) < 0 ? -1 : mpfr_cmp_q(s[0], bound.get_mpq_t()) > 0 ? 1 : 0;
    for (int e = 0; e < 2; ++e) mpfr_clears(t[e], s[e], pe[e], qe[e], nullptr);
    mpfr_clear(x);
    if (sign) return sign;
  }
  beyond_limit(ptr, "a binomial tail too close to its bound to decide (docs/certificate-spec.md, Limits)");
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
  expect_keys(params, "/params", {"rule", "step_size", "runs", "delta", "alpha", "seed", "run_seed", "q0", "n"});
  const std::string &rule = str_at(params, "/params", "rule"), &step = str_at(params, "/params", "step_size");
  if (rule != "q-learning" && rule != "ttql" && rule != "ttql-safe")
    reject("/params/rule", "expected q-learning, ttql or ttql-safe");
  if (step != "analysis" && step != "algorithm1" && step != "constant")
    reject("/params/step_size", "expected analysis, algorithm1 or constant");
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
  int retries = 8;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child("/rows", i);
    const Node& row = rows[i];
    expect_keys(row, rp,
                {"n", "hypothesis_holds", "hypothesis_undecided", "violations", "undecided", "rate", "verdict"});
    const std::uint64_t n = index(ns[i], child("/params/n", i), kMaxAuditN + 1);
    if (n <= previous) reject(child("/params/n", i), "n >= 1, strictly increasing");
    if (index(at(row, rp, "n"), child(rp, "n"), kMaxAuditN + 1) != (previous = n))
      reject(child(rp, "n"), "differs from /params/n");
    auto count = [&](const char* k) { return index(at(row, rp, k), child(rp, k), runs + 1); };
    const std::uint64_t m = count("hypothesis_holds"), hu = count("hypothesis_undecided"), v = count("violations"),
                        u = count("undecided");
    if (m + hu > runs) reject(rp, "more runs counted than were run");
    if (v + u > m) reject(rp, "more violations than runs satisfying the hypothesis");
    const Node& rate_node = at(row, rp, "rate");
    const Interval rate = interval(rate_node, child(rp, "rate"));
    for (const char* k : {"lo", "hi"}) rational(at(rate_node, "", k), child(child(rp, "rate"), k), kMaxAuditDigits);
    // verdict: violated iff P(X >= v | delta) < alpha/2; consistent unless that holds for v + u
    auto rejects = [&](std::uint64_t k) { return k > 0 && tail_sign(m, k, delta, alpha / 2, rp, retries) < 0; };
    const std::string expected = m == 0            ? "no-runs"
                                 : rejects(v)      ? "violated"
                                 : !rejects(v + u) ? "consistent"
                                                   : "undecided";
    if (str_at(row, rp, "verdict") != expected) reject(child(rp, "verdict"), "the counts give '" + expected + "'");
    if (m == 0 && !(rate == Interval{0, 1}))
      reject(child(rp, "rate"), "no run satisfies the hypothesis: the rate is [0, 1]");
    if (m == 0) continue;
    // rate.lo <= L(v): P(X >= v | rate.lo) < alpha/2 (or rate.lo = 0); rate.hi >= U(v + u).
    if (rate.lo < 0 || rate.hi > 1) reject(child(rp, "rate"), "outside [0, 1]");
    if (rate.lo > 0 && !(v > 0 && tail_sign(m, v, rate.lo, alpha / 2, rp, retries) < 0))
      reject(child(rp, "rate"), "lower end above the Clopper-Pearson lower bound");
    if (rate.hi < 1 && !(v + u < m && tail_sign(m, v + u + 1, rate.hi, 1 - alpha / 2, rp, retries) > 0))
      reject(child(rp, "rate"), "upper end below the Clopper-Pearson upper bound");
  }
}

}  // namespace chk
