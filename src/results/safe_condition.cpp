#include "ttql/results/safe_condition.hpp"

#include <algorithm>
#include <stdexcept>

#include "ttql/solve/exact_solver.hpp"

namespace ttql {
namespace {

Rational max_abs_difference(const std::vector<Rational>& a, const std::vector<Rational>& b) {
  Rational worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max<Rational>(worst, abs(a[i] - b[i]));
  return worst;
}

// max_sa |q(s,a) - r(s,a) - gamma max_a' q(s'_sa, a')|.
Rational sampled_residual(const Mdp& m, const std::vector<std::uint32_t>& draws, const std::vector<Rational>& q) {
  Rational worst = 0;
  for (std::size_t sa = 0; sa < m.pairs(); ++sa) {
    const std::size_t s = draws[sa];
    Rational v = q[s * m.actions];
    for (std::size_t a = 1; a < m.actions; ++a) v = std::max<Rational>(v, q[s * m.actions + a]);
    worst = std::max<Rational>(worst, abs(q[sa] - m.reward[sa] - m.gamma * v));
  }
  return worst;
}

}  // namespace

SafeConditionResult safe_condition_exact(const Mdp& target, const std::vector<Rational>& q_source,
                                         const std::vector<Rational>& q_current) {
  if (q_source.size() != target.pairs() || q_current.size() != target.pairs())
    throw std::invalid_argument("safe condition: Q tables must have one entry per (s, a)");
  const auto rows = scale_rows(target);
  SafeConditionResult r;
  r.mnbe_source = bellman_residual_exact(target, rows, q_source);
  r.mnbe_current = bellman_residual_exact(target, rows, q_current);
  r.transfer = r.mnbe_source <= r.mnbe_current;
  return r;
}

SafeConditionResult oracle_safe_condition_exact(const std::vector<Rational>& q_star, const std::vector<Rational>& q_source,
                                                const std::vector<Rational>& q_current) {
  if (q_source.size() != q_star.size() || q_current.size() != q_star.size())
    throw std::invalid_argument("oracle safe condition: Q tables must have one entry per (s, a)");
  SafeConditionResult r;
  r.mnbe_source = max_abs_difference(q_source, q_star);
  r.mnbe_current = max_abs_difference(q_current, q_star);
  r.transfer = r.mnbe_source <= r.mnbe_current;
  return r;
}

SafeConditionResult sampled_safe_condition_exact(const Mdp& target, const std::vector<std::uint32_t>& draws,
                                                 const std::vector<Rational>& q_source,
                                                 const std::vector<Rational>& q_current) {
  if (q_source.size() != target.pairs() || q_current.size() != target.pairs() || draws.size() != target.pairs())
    throw std::invalid_argument("sampled safe condition: Q tables and draws must have one entry per (s, a)");
  for (auto s : draws)
    if (s >= target.states) throw std::invalid_argument("sampled safe condition: a draw outside the states");
  SafeConditionResult r;
  r.mnbe_source = sampled_residual(target, draws, q_source);
  r.mnbe_current = sampled_residual(target, draws, q_current);
  r.transfer = r.mnbe_source <= r.mnbe_current;
  return r;
}

}  // namespace ttql
