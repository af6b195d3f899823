#include "ttql/results/delta.hpp"

#include <cmath>

#include "ttql/core/decide.hpp"

namespace ttql {
namespace {

// x - y for doubles, exactly.
Rational exact_difference(double x, double y) { return Rational(x) - Rational(y); }

// Both enclosures are q_hat +- radius with q_hat doubles at one scale 2^scale: every entry's
// enclosure of |Q_a - Q_b| is [max(|D| - R, 0), |D| + R] with D = q_hat_a - q_hat_b and
// R = radius_a + radius_b, so the supremum is [max(M - R, 0), M + R] for M = max |D|,
// attained first where |D| is. M is found in doubles: rounding is monotone, so the exact
// maximisers are among the entries whose rounded |D| is largest, which are compared exactly.
SupDistance dyadic_sup_distance(const QStarCertificate& a, const QStarCertificate& b) {
  const std::vector<double> &x = a.q_hat_dyadic, &y = b.q_hat_dyadic;
  auto rounded = [&](std::size_t i) { return x[i] >= y[i] ? x[i] - y[i] : y[i] - x[i]; };  // of |D| >= 0
  double largest = 0;
  for (std::size_t i = 0; i < x.size(); ++i) largest = std::max(largest, rounded(i));
  std::size_t argmax = 0;
  Rational m = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (rounded(i) != largest) continue;
    const Rational d = abs_q(exact_difference(x[i], y[i]));
    if (d > m) m = d, argmax = i;
  }
  if (a.q_hat_scale > 0) mpq_mul_2exp(m.backend().data(), m.backend().data(), static_cast<mp_bitcnt_t>(a.q_hat_scale));
  if (a.q_hat_scale < 0) mpq_div_2exp(m.backend().data(), m.backend().data(), static_cast<mp_bitcnt_t>(-a.q_hat_scale));
  const Rational r = a.radius + b.radius;
  return SupDistance{RatInterval{m > r ? Rational(m - r) : Rational(0), m + r}, argmax};
}

}  // namespace

SupDistance sup_distance(const CubeMdp& a, const CubeMdp& b) {
  if (&a == &b) return {RatInterval::point(0), 0};  // the same MDP: exactly zero
  if (a.cert.q_hat_rational.empty() && b.cert.q_hat_rational.empty() && a.cert.q_hat_scale == b.cert.q_hat_scale &&
      a.cert.size() == b.cert.size())
    return dyadic_sup_distance(a.cert, b.cert);
  SupDistance d{RatInterval::point(0), 0};
  for (std::size_t i = 0; i < a.cert.size(); ++i) {
    RatInterval e = abs_difference(a.cert.enclosure(i), b.cert.enclosure(i));
    if (e.hi > d.value.hi) d.argmax = i;
    d.value = max_of(d.value, e);
  }
  return d;
}

Instance delta_instance(const CornerCube& cube, const SupDistance& delta) {
  const std::size_t actions = cube.distinct[cube.source].mdp.actions;
  Instance in;
  in.theorem = "delta";
  in.lhs = delta.value;
  in.rhs = delta.value;
  in.verdict = enclosure_verdict();
  in.of = DeltaOf{cube.source == cube.target,
                  TableIndex{delta.argmax / actions, delta.argmax % actions}};
  return in;
}

}  // namespace ttql
