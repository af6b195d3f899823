#include "ttql/solve/value_iteration.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>

#include "ttql/solve/exact_solver.hpp"

namespace ttql {
namespace {

// A vector of MPFR numbers that clears itself.
class MpfrVector {
 public:
  MpfrVector(std::size_t n, unsigned precision) : v_(n) {
    for (auto& x : v_) {
      mpfr_init2(&x, precision);
      mpfr_set_zero(&x, 1);
    }
  }
  ~MpfrVector() {
    for (auto& x : v_) mpfr_clear(&x);
  }
  MpfrVector(const MpfrVector&) = delete;
  MpfrVector& operator=(const MpfrVector&) = delete;
  mpfr_ptr operator[](std::size_t i) { return &v_[i]; }
  void swap(MpfrVector& o) { v_.swap(o.v_); }

 private:
  std::vector<__mpfr_struct> v_;
};

}  // namespace

ValueIterationResult value_iteration_mpfr(const Mdp& m, unsigned precision, const Rational& max_width,
                                          int max_iterations) {
  const std::size_t n = m.pairs();
  MpfrVector p(m.nonzeros(), precision), r(n, precision), q(n, precision), q_next(n, precision),
      v(m.states, precision), scratch(3, precision);
  // The heuristic convergence test in 64-bit MPFR numbers (no double: values may exceed
  // DBL_MAX, and 1 - gamma may round to 0 in a double).
  MpfrVector v_previous(m.states, 64), heuristic(3, 64);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mpfr_set_q(r[i], m.reward[i].backend().data(), MPFR_RNDN);
    for (const auto& t : m.rows[i]) mpfr_set_q(p[k++], t.probability.backend().data(), MPFR_RNDN);
  }
  mpfr_ptr gamma = scratch[0];
  mpfr_ptr acc = scratch[1];
  mpfr_ptr product = scratch[2];
  mpfr_set_q(gamma, m.gamma.backend().data(), MPFR_RNDN);
  mpfr_ptr change = heuristic[0], difference = heuristic[1], threshold = heuristic[2];
  // looks converged once gamma * change <= width (1 - gamma) / 4, change = gamma max |v_k - v_{k-1}|
  const Rational threshold_q = m.gamma == 0 ? Rational(0) : max_width * (1 - m.gamma) / (4 * m.gamma * m.gamma);
  mpfr_set_q(threshold, threshold_q.backend().data(), MPFR_RNDN);
  const std::vector<ScaledRow> rows = scale_rows(m);
  const Rational one_minus_gamma = 1 - m.gamma;

  ValueIterationResult result;
  int last_check = -1000;
  std::vector<Rational> q_hat(n);
  for (result.iterations = 1; result.iterations <= max_iterations; ++result.iterations) {
    // The heuristic convergence test watches v = max_a q: ||Q_{k+1} - Q_k|| <= gamma ||v_k - v_{k-1}||.
    mpfr_set_zero(change, 1);
    for (std::size_t s = 0; s < m.states; ++s) {
      mpfr_set(v[s], q[s * m.actions], MPFR_RNDN);
      for (std::size_t a = 1; a < m.actions; ++a) mpfr_max(v[s], v[s], q[s * m.actions + a], MPFR_RNDN);
      mpfr_sub(difference, v[s], v_previous[s], MPFR_RNDN);
      mpfr_abs(difference, difference, MPFR_RNDN);
      mpfr_max(change, change, difference, MPFR_RNDN);
      mpfr_set(v_previous[s], v[s], MPFR_RNDN);
    }
    k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      mpfr_set_zero(acc, 1);
      for (const auto& t : m.rows[i]) {
        mpfr_mul(product, p[k++], v[t.next], MPFR_RNDN);  // mul + add beats mpfr_fma here
        mpfr_add(acc, acc, product, MPFR_RNDN);
      }
      mpfr_fma(q_next[i], gamma, acc, r[i], MPFR_RNDN);
    }
    q.swap(q_next);
    const bool looks_done = mpfr_lessequal_p(change, threshold) || result.iterations == max_iterations;
    if (!looks_done || result.iterations - last_check < 10) continue;
    last_check = result.iterations;
    for (std::size_t i = 0; i < n; ++i) mpfr_get_q(q_hat[i].backend().data(), q[i]);
    result.radius = bellman_residual_exact(m, rows, q_hat) / one_minus_gamma;
    if (2 * result.radius <= max_width) {
      result.width_reached = true;
      break;
    }
  }
  if (last_check != result.iterations && !result.width_reached) {
    for (std::size_t i = 0; i < n; ++i) mpfr_get_q(q_hat[i].backend().data(), q[i]);
    result.radius = bellman_residual_exact(m, rows, q_hat) / one_minus_gamma;
  }
  result.iterations = std::min(result.iterations, max_iterations);
  result.q.reserve(n);
  for (std::size_t i = 0; i < n; ++i) result.q.push_back(RatInterval{q_hat[i] - result.radius, q_hat[i] + result.radius});
  return result;
}

std::uint64_t value_iteration_iterations_needed(const Mdp& m, unsigned precision, const Rational& max_width) {
  const Rational r = reward_sup_norm(m);
  if (r == 0 || m.gamma == 0) return 1;
  std::size_t longest = 0;
  for (const auto& row : m.rows) longest = std::max(longest, row.size());
  // The residual to reach, in units of ||r||: width (1 - gamma) / 2, or the rounding floor
  // (L + 2) 2^-p / (1 - gamma), whichever is larger; then k = ln(target) / ln gamma.
  mpfr_t target, floor, one_minus_gamma, log_gamma;
  mpfr_inits2(64, target, floor, one_minus_gamma, log_gamma, nullptr);
  const Rational width_target = max_width * (1 - m.gamma) / 2 / r;
  mpfr_set_q(target, width_target.backend().data(), MPFR_RNDN);
  mpfr_set_q(one_minus_gamma, Rational(1 - m.gamma).backend().data(), MPFR_RNDN);
  mpfr_set_ui_2exp(floor, static_cast<unsigned long>(longest + 2), -static_cast<mpfr_exp_t>(precision), MPFR_RNDN);
  mpfr_div(floor, floor, one_minus_gamma, MPFR_RNDN);
  mpfr_max(target, target, floor, MPFR_RNDN);
  std::uint64_t needed = 1;
  if (mpfr_cmp_ui(target, 1) < 0) {
    mpfr_neg(one_minus_gamma, one_minus_gamma, MPFR_RNDN);
    mpfr_log1p(log_gamma, one_minus_gamma, MPFR_RNDN);  // ln gamma, accurate for gamma near 1
    mpfr_log(target, target, MPFR_RNDN);
    mpfr_div(target, target, log_gamma, MPFR_RNDN);  // both negative
    mpfr_ceil(target, target);
    needed = mpfr_cmp_ui_2exp(target, 1, 62) >= 0 ? std::uint64_t{1} << 62 : std::max<std::uint64_t>(1, mpfr_get_ui(target, MPFR_RNDN));
  }
  mpfr_clears(target, floor, one_minus_gamma, log_gamma, nullptr);
  return needed;
}

}  // namespace ttql
