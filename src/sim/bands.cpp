#include "ttql/sim/bands.hpp"

#include <cmath>
#include <stdexcept>

namespace ttql {
namespace {

// The continued fraction of the incomplete beta function (modified Lentz).
double beta_fraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + num * d;
    c = 1 + num / c;
    if (std::fabs(d) < tiny) d = tiny;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + num * d;
    c = 1 + num / c;
    if (std::fabs(d) < tiny) d = tiny;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1) < 1e-15) break;
  }
  return h;
}

// The regularized incomplete beta function I_x(a, b), 0 <= x <= 1.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * beta_fraction(a, b, x) / a;
  return 1 - front * beta_fraction(b, a, 1 - x) / b;
}

// P(T > t) for t >= 0: I_{df/(df+t^2)}(df/2, 1/2) / 2.
double t_upper_tail(double t, double df) { return 0.5 * incomplete_beta(df / 2, 0.5, df / (df + t * t)); }

}  // namespace

double student_t_975(std::size_t df) {
  if (df == 0) throw std::invalid_argument("Student's t needs at least one degree of freedom");
  const double v = static_cast<double>(df);
  double lo = 0, hi = 1;
  while (t_upper_tail(hi, v) > 0.025) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_upper_tail(mid, v) > 0.025 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void StepStats::add(const std::vector<double>& curve) {
  if (curve.size() != mean_.size()) throw std::invalid_argument("StepStats: a curve of the wrong length");
  ++units_;
  const double k = static_cast<double>(units_);
  for (std::size_t n = 0; n < curve.size(); ++n) {
    const double d = curve[n] - mean_[n];
    mean_[n] += d / k;
    m2_[n] += d * (curve[n] - mean_[n]);
  }
  t_ = units_ > 1 ? student_t_975(units_ - 1) : 0;
}

double StepStats::sd(std::size_t n) const {
  return units_ > 1 ? std::sqrt(std::max(0.0, m2_[n]) / static_cast<double>(units_ - 1)) : 0;
}

double StepStats::half_width(std::size_t n) const {
  return units_ > 1 ? t_ * sd(n) / std::sqrt(static_cast<double>(units_)) : 0;
}

}  // namespace ttql
