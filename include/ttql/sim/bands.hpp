// Curves over many runs: per-step means and 95% Student-t confidence intervals.
// These summarise simulations (double precision); they are statistics, not certificates.
#pragma once
#include <cstddef>
#include <vector>

namespace ttql {

// The 0.975 quantile of Student's t distribution with df >= 1 degrees of freedom, to about
// 1e-10 relative (bisection on the CDF, by the regularized incomplete beta function).
// Throws std::invalid_argument for df = 0.
double student_t_975(std::size_t df);

// Per-step running means and sums of squared deviations (Welford) over "units" (runs, or
// per-target means of runs), and from them the mean and a two-sided 95% t-interval
// mean +- t_{0.975, m-1} sd / sqrt(m) at each step. With one unit there is no interval:
// lo = hi = mean.
class StepStats {
 public:
  explicit StepStats(std::size_t steps = 0) : mean_(steps, 0.0), m2_(steps, 0.0) {}
  // Adds one unit's curve; throws std::invalid_argument if its length differs.
  void add(const std::vector<double>& curve);
  std::size_t units() const { return units_; }
  std::size_t steps() const { return mean_.size(); }
  double mean(std::size_t n) const { return mean_[n]; }
  double sd(std::size_t n) const;          // sample standard deviation (0 with one unit)
  double half_width(std::size_t n) const;  // t_{0.975, m-1} sd / sqrt(m) (0 with one unit)
  double lo(std::size_t n) const { return mean_[n] - half_width(n); }
  double hi(std::size_t n) const { return mean_[n] + half_width(n); }

 private:
  std::vector<double> mean_, m2_;
  std::size_t units_ = 0;
  double t_ = 0;  // t_{0.975, units - 1}, cached
};

}  // namespace ttql
