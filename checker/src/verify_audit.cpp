// Rule 14: Theorem 1 audit certificates (theorem "thm1.audit"). The simulation itself is
// re-run from the certificate's seeds (its "rerun" line); what is checked here is that each
// row's counts are consistent and that its verdict and Clopper-Pearson bounds follow from
// them, with exact binomial tails of this checker's own.
#include <gmpxx.h>

#include "checker.hpp"

namespace chk {
namespace {

// P(X >= k), X ~ Binomial(n, p), exactly.
mpq_class tail_at_least(std::size_t n, std::size_t k, const mpq_class& p) {
  if (k == 0) return 1;
  mpq_class sum = 0, q = 1 - p;
  for (std::size_t j = k; j <= n; ++j) {
    mpz_class c;
    mpz_bin_uiui(c.get_mpz_t(), n, j);
    mpq_class pj, qj;
    mpz_class pn, pd, qn, qd;
    mpz_pow_ui(pn.get_mpz_t(), p.get_num_mpz_t(), j);
    mpz_pow_ui(pd.get_mpz_t(), p.get_den_mpz_t(), j);
    mpz_pow_ui(qn.get_mpz_t(), q.get_num_mpz_t(), n - j);
    mpz_pow_ui(qd.get_mpz_t(), q.get_den_mpz_t(), n - j);
    mpq_class term(c * pn * qn, pd * qd);
    term.canonicalize();
    sum += term;
  }
  return sum;
}

// The data reject "rate <= p0": P(X >= k | p0) < alpha / 2.
bool rejects(std::size_t n, std::size_t k, const mpq_class& alpha, const mpq_class& p0) {
  return k > 0 && tail_at_least(n, k, p0) < alpha / 2;
}

}  // namespace

void verify_audit(const Node& doc) {
  expect_keys(doc, "", {"format", "tool", "input", "theorem", "params", "statement", "delta_mne_source", "rows", "rerun"});
  if (str(at(doc, "", "tool"), "/tool").rfind("ttql-certify ", 0) != 0) reject("/tool", "expected 'ttql-certify VERSION'");
  str(at(doc, "", "statement"), "/statement");
  str(at(doc, "", "rerun"), "/rerun");
  const Node& params = at(doc, "", "params");
  expect_keys(params, "/params", {"rule", "step_size", "runs", "delta", "alpha", "seed", "run_seed", "q0", "n"});
  const std::size_t runs = index(at(params, "/params", "runs"), "/params/runs", 100001);
  if (runs == 0) reject("/params/runs", "at least one run");
  const mpq_class delta = rational(at(params, "/params", "delta"), "/params/delta");
  const mpq_class alpha = rational(at(params, "/params", "alpha"), "/params/alpha");
  if (delta <= 0 || delta >= 1) reject("/params/delta", "must be in (0, 1)");
  if (alpha <= 0 || alpha >= 1) reject("/params/alpha", "must be in (0, 1)");
  const Node& ns = at(params, "/params", "n");
  const Node& rows = at(doc, "", "rows");
  if (rows.kind != Node::array || ns.kind != Node::array || rows.items.size() != ns.items.size() || rows.items.empty())
    reject("/rows", "expected one row per n of /params/n");
  for (std::size_t i = 0; i < rows.items.size(); ++i) {
    const std::string rp = child("/rows", i);
    const Node& row = rows.items[i];
    expect_keys(row, rp, {"n", "hypothesis_holds", "hypothesis_undecided", "violations", "undecided", "rate", "verdict"});
    if (index(at(row, rp, "n"), child(rp, "n"), std::size_t{1} << 40) != index(ns.items[i], child("/params/n", i), std::size_t{1} << 40))
      reject(child(rp, "n"), "differs from /params/n");
    const std::size_t m = index(at(row, rp, "hypothesis_holds"), child(rp, "hypothesis_holds"), runs + 1);
    const std::size_t hu = index(at(row, rp, "hypothesis_undecided"), child(rp, "hypothesis_undecided"), runs + 1);
    const std::size_t v = index(at(row, rp, "violations"), child(rp, "violations"), runs + 1);
    const std::size_t u = index(at(row, rp, "undecided"), child(rp, "undecided"), runs + 1);
    if (m + hu > runs) reject(rp, "more runs counted than were run");
    if (v + u > m) reject(rp, "more violations than runs satisfying the hypothesis");
    const Interval rate = interval(at(row, rp, "rate"), child(rp, "rate"));
    const std::string& verdict = str(at(row, rp, "verdict"), child(rp, "verdict"));
    std::string expected;
    if (m == 0) expected = "no-runs";
    else if (rejects(m, v, alpha, delta)) expected = "violated";
    else if (!rejects(m, v + u, alpha, delta)) expected = "consistent";
    else expected = "undecided";
    if (verdict != expected) reject(child(rp, "verdict"), "the counts give '" + expected + "'");
    if (m == 0) continue;
    // rate.lo <= L(v): P(X >= v | rate.lo) < alpha/2 (or rate.lo = 0); rate.hi >= U(v + u).
    if (rate.lo < 0 || rate.hi > 1) reject(child(rp, "rate"), "outside [0, 1]");
    if (rate.lo > 0 && !(v > 0 && tail_at_least(m, v, rate.lo) < alpha / 2))
      reject(child(rp, "rate"), "lower end above the Clopper-Pearson lower bound");
    if (rate.hi < 1 && !(v + u < m && tail_at_least(m, v + u + 1, rate.hi) > 1 - alpha / 2))
      reject(child(rp, "rate"), "upper end below the Clopper-Pearson upper bound");
  }
}

}  // namespace chk
