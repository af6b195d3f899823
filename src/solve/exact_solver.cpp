#include "ttql/solve/exact_solver.hpp"

#include <flint/fmpz.h>
#include <flint/fmpz_mat.h>

#include <algorithm>
#include <stdexcept>

namespace ttql {

std::vector<ScaledRow> scale_rows(const Mdp& m) {
  std::vector<ScaledRow> out(m.pairs());
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    Integer den = 1;
    std::vector<Rational> p;
    p.reserve(m.rows[i].size());
    for (const auto& t : m.rows[i]) {
      p.push_back(t.probability.value());
      mpz_lcm(den.backend().data(), den.backend().data(), mpq_denref(p.back().backend().data()));
    }
    out[i].den = den;
    out[i].num.reserve(m.rows[i].size());
    for (std::size_t k = 0; k < p.size(); ++k)
      out[i].num.emplace_back(m.rows[i][k].next, numerator(p[k]) * (den / denominator(p[k])));
  }
  return out;
}

namespace {

// Fraction-free LU instead of Dixon's solver above this many bits of the system's largest
// integer per state (docs/benchmarks.md).
constexpr std::size_t kFfluBitsPerState = 1200;

// q(s,a) = r(s,a) + gamma * (sum_s' num * y_s') / (den * y_den) for state values y / y_den.
std::vector<Rational> backup_from_values(const Mdp& m, const std::vector<ScaledRow>& rows,
                                          const std::vector<Integer>& y, const Integer& y_den) {
  std::vector<Rational> q(m.pairs());
  Integer dot;
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    dot = 0;
    for (const auto& [s, n] : rows[i].num) mpz_addmul(dot.backend().data(), n.backend().data(), y[s].backend().data());
    Rational expectation(dot, rows[i].den * y_den);
    canonicalize(expectation);
    q[i] = m.reward[i] + m.gamma * expectation;
  }
  return q;
}

// max_a q(s,a) for every s, as integers over one common denominator.
void values_over_common_denominator(const Mdp& m, const std::vector<Rational>& q, std::vector<Integer>& y, Integer& den) {
  std::vector<const Rational*> best(m.states);
  den = 1;
  for (std::size_t s = 0; s < m.states; ++s) {
    best[s] = &q[s * m.actions];
    for (std::size_t a = 1; a < m.actions; ++a)
      if (q[s * m.actions + a] > *best[s]) best[s] = &q[s * m.actions + a];
    mpz_lcm(den.backend().data(), den.backend().data(), mpq_denref(best[s]->backend().data()));
  }
  y.resize(m.states);
  for (std::size_t s = 0; s < m.states; ++s) y[s] = numerator(*best[s]) * (den / denominator(*best[s]));
}

// FLINT's integer matrices, freed on every path.
struct FmpzMat {
  fmpz_mat_t m;
  FmpzMat(slong rows, slong cols) { fmpz_mat_init(m, rows, cols); }
  ~FmpzMat() { fmpz_mat_clear(m); }
  FmpzMat(const FmpzMat&) = delete;
  FmpzMat& operator=(const FmpzMat&) = delete;
};
struct Fmpz {
  fmpz_t z;
  Fmpz() { fmpz_init(z); }
  ~Fmpz() { fmpz_clear(z); }
  Fmpz(const Fmpz&) = delete;
  Fmpz& operator=(const Fmpz&) = delete;
};

// Solves (I - gamma P_pi) v = r_pi exactly. Returns y and den > 0 with v = y / den.
void evaluate_policy_exact(const Mdp& m, const std::vector<ScaledRow>& rows, const std::vector<std::size_t>& policy,
                           std::vector<Integer>& y, Integer& den) {
  const std::size_t n = m.states;
  const slong size = static_cast<slong>(n);
  const Integer g_num = numerator(m.gamma), g_den = denominator(m.gamma);
  // Row s times (g_den * den_s * r_den) gives an integer equation M v = b.
  FmpzMat M(size, size), b(size, 1), x(size, 1);
  Integer entry;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t i = s * m.actions + policy[s];
    const Rational& r = m.reward[i];
    const slong row = static_cast<slong>(s);
    const Integer off = g_num * denominator(r);
    entry = g_den * rows[i].den * denominator(r);
    fmpz_set_mpz(fmpz_mat_entry(M.m, row, row), entry.backend().data());
    for (const auto& [t, num] : rows[i].num) {
      fmpz* e = fmpz_mat_entry(M.m, row, static_cast<slong>(t));
      entry = off * num;
      Fmpz term;
      fmpz_set_mpz(term.z, entry.backend().data());
      fmpz_sub(e, e, term.z);
    }
    entry = numerator(r) * g_den * rows[i].den;
    fmpz_set_mpz(fmpz_mat_entry(b.m, row, 0), entry.backend().data());
  }
  // I - gamma P_pi is a nonsingular M-matrix; FLINT's p-adic (Dixon) solver, or its
  // fraction-free LU, gives x / d exactly. A singular answer is a bug, never a verdict.
  // Dixon lifts one word per step over entries of B bits: about n^3 B^2 word operations,
  // quadratic in the data's digits (a 2x2 with a 10^6-digit reward: minutes). Fraction-free
  // LU does n^3 products of up to n B bits with GMP's fast multiplication: better once B
  // is large against n.
  std::size_t bits = 0;
  for (slong r = 0; r < size; ++r) {
    for (slong c = 0; c < size; ++c) bits = std::max<std::size_t>(bits, fmpz_bits(fmpz_mat_entry(M.m, r, c)));
    bits = std::max<std::size_t>(bits, fmpz_bits(fmpz_mat_entry(b.m, r, 0)));
  }
  Fmpz d;
  const bool fflu = bits > kFfluBitsPerState * n;
  if (!(fflu ? fmpz_mat_solve_fflu(x.m, d.z, M.m, b.m) : fmpz_mat_solve_dixon_den(x.m, d.z, M.m, b.m)) ||
      fmpz_is_zero(d.z))
    throw std::logic_error("exact evaluation: singular system for an M-matrix");
  y.resize(n);
  for (std::size_t s = 0; s < n; ++s) fmpz_get_mpz(y[s].backend().data(), fmpz_mat_entry(x.m, static_cast<slong>(s), 0));
  fmpz_get_mpz(den.backend().data(), d.z);
  if (den < 0) {
    den = -den;
    for (auto& v : y) v = -v;
  }
}

}  // namespace

std::vector<Rational> bellman_backup_exact(const Mdp& m, const std::vector<ScaledRow>& rows, const std::vector<Rational>& q) {
  std::vector<Integer> y;
  Integer den;
  values_over_common_denominator(m, q, y, den);
  return backup_from_values(m, rows, y, den);
}

Rational bellman_residual_exact(const Mdp& m, const std::vector<ScaledRow>& rows, const std::vector<Rational>& q) {
  std::vector<Rational> tq = bellman_backup_exact(m, rows, q);
  Rational worst = 0, d;
  for (std::size_t i = 0; i < q.size(); ++i) {
    d = tq[i] - q[i];
    if (d < 0) d = -d;
    if (d > worst) worst = d;
  }
  return worst;
}

ExactSolution solve_exact(const Mdp& m, std::vector<std::size_t> policy) {
  if (m.states > kExactMaxStates) throw std::logic_error("solve_exact: too many states for exact mode");
  if (policy.size() != m.states) throw std::logic_error("solve_exact: policy has the wrong size");
  const std::vector<ScaledRow> rows = scale_rows(m);
  ExactSolution sol;
  std::vector<Integer> y;
  Integer den;
  // Each round strictly improves the policy, so the loop ends (finitely many policies).
  while (true) {
    evaluate_policy_exact(m, rows, policy, y, den);
    ++sol.evaluations;
    std::vector<Rational> q = backup_from_values(m, rows, y, den);
    bool improved = false;
    for (std::size_t s = 0; s < m.states; ++s) {
      const Rational v(y[s], den);
      Rational vc = v;
      canonicalize(vc);
      if (q[s * m.actions + policy[s]] != vc) throw std::logic_error("exact evaluation: Q(s, pi(s)) != V(s)");
      std::size_t best = 0;
      for (std::size_t a = 1; a < m.actions; ++a)
        if (q[s * m.actions + a] > q[s * m.actions + best]) best = a;
      if (q[s * m.actions + best] > vc) {
        policy[s] = best;
        improved = true;
      }
    }
    if (!improved) {
      // Exact Bellman optimality: q = r + gamma P v with v(s) = q(s, pi(s)) = max_a q(s, a).
      for (std::size_t s = 0; s < m.states; ++s) {
        std::size_t best = 0;
        for (std::size_t a = 1; a < m.actions; ++a)
          if (q[s * m.actions + a] > q[s * m.actions + best]) best = a;
        policy[s] = best;  // canonical: smallest optimal action
      }
      sol.policy = policy;
      sol.q = std::move(q);
      return sol;
    }
  }
}

}  // namespace ttql
