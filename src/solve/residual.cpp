#include "ttql/solve/residual.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <stdexcept>

#include "ttql/core/double_interval.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/rounding.hpp"

namespace ttql {

OutwardModel to_outward_model(const Mdp& m, long reward_scale) {
  OutwardModel o;
  DoubleModel& up = o.upper;
  o.reward_scale = reward_scale;
  up.states = m.states;
  up.actions = m.actions;
  o.reward_lo.resize(m.pairs());
  up.reward.resize(static_cast<Eigen::Index>(m.pairs()));
  up.P.resize(static_cast<Eigen::Index>(m.pairs()), static_cast<Eigen::Index>(m.states));
  up.P.reserve(static_cast<Eigen::Index>(m.nonzeros()));
  o.p_inexact.assign((m.nonzeros() + 63) / 64, 0);
  std::vector<std::size_t> slow_rewards;                                           // left for the MPFR path
  std::vector<std::pair<std::size_t, const CompactRational*>> slow_probabilities;  // (slot, value)
  {
    // One rounding-mode switch for the whole pass; entries whose numerator or denominator
    // exceed 53 bits are converted afterwards by MPFR, outside this scope.
    UpwardRoundingScope upward;
    double n, d;
    std::size_t k = 0;  // the slot of the next stored value: rows are sorted, inserted in order
    for (std::size_t i = 0; i < m.pairs(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      if (reward_scale == 0 && exact_double_parts(m.reward[i], n, d)) {
        // Reads the denominator in place: denominator() would copy it.
        mpz_srcptr den = mpq_denref(m.reward[i].backend().data());
        outward_from_parts(n, d, mpz_scan1(den, 0) + 1 == mpz_sizeinbase(den, 2), o.reward_lo[i], up.reward[row]);
      } else {
        slow_rewards.push_back(i);
      }
      up.P.startVec(row);
      for (const auto& t : m.rows[i]) {
        double& hi = up.P.insertBack(row, static_cast<Eigen::Index>(t.next));
        if (exact_double_parts(t.probability, n, d)) {
          hi = n / d;  // rounded up; exact iff the reduced denominator is a power of two
          if (!denominator_is_power_of_two(t.probability)) o.p_inexact[k / 64] |= std::uint64_t{1} << (k % 64);
        } else {
          slow_probabilities.emplace_back(k, &t.probability);
        }
        ++k;
      }
    }
  }
  up.P.finalize();
  for (std::size_t i : slow_rewards) {
    o.reward_lo[i] = to_double_down(m.reward[i], reward_scale);
    up.reward[static_cast<Eigen::Index>(i)] = to_double_up(m.reward[i], reward_scale);
  }
  double* p_hi = up.P.valuePtr();
  for (const auto& [k, x] : slow_probabilities) {
    const Rational value = x->value();
    const double lo = to_double_down(value), hi = to_double_up(value);  // both correctly rounded, >= 0
    if (lo != hi) {
      if (std::bit_cast<std::uint64_t>(hi) - 1 != std::bit_cast<std::uint64_t>(lo))
        throw std::logic_error("to_outward_model: a probability's outward doubles are not neighbours");
      o.p_inexact[k / 64] |= std::uint64_t{1} << (k % 64);
    }
    p_hi[k] = hi;
  }
  o.gamma_lo = to_double_down(m.gamma);
  o.gamma_hi = to_double_up(m.gamma);
  up.gamma = o.gamma_hi < 1 ? o.gamma_hi : o.gamma_lo;  // gamma_lo < 1: the exact gamma is
  return o;
}

double residual_upper_bound(const OutwardModel& o, const std::vector<double>& q) {
  const DoubleModel& up = o.upper;
  TTQL_EXPECT(q.size() == up.states * up.actions, "one Q entry per (s, a)");
  for (double x : q)
    if (!std::isfinite(x)) throw std::domain_error("residual_upper_bound: non-finite Q entry");
  // max is exact in floating point, so v needs no rounding.
  std::vector<double> v(up.states);
  for (std::size_t s = 0; s < up.states; ++s)
    v[s] = *std::max_element(q.begin() + static_cast<std::ptrdiff_t>(s * up.actions),
                             q.begin() + static_cast<std::ptrdiff_t>((s + 1) * up.actions));
  const int* row_start = up.P.outerIndexPtr();
  const int* next = up.P.innerIndexPtr();
  const double* p_hi = up.P.valuePtr();
  const DoubleIntervalScope upward;
  const DoubleInterval gamma(o.gamma_lo, o.gamma_hi);
  double worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    // sum_k P v[next] lies in [-negative_lo, hi]: with 0 <= p_lo <= P <= p_hi, P v is between
    // p_lo v and p_hi v in the order of v's sign; both ends rounded up (the lower by negation).
    // The interval type's products would test every sign: this is its innermost loop.
    double hi = 0, negative_lo = 0;
    for (auto k = static_cast<std::size_t>(row_start[i]); k < static_cast<std::size_t>(row_start[i + 1]); ++k) {
      const double x = v[static_cast<std::size_t>(next[k])];
      const bool nonnegative = x >= 0;
      const double lo_k = o.p_lo(k);
      hi += (nonnegative ? p_hi[k] : lo_k) * x;
      negative_lo += -(nonnegative ? lo_k : p_hi[k]) * x;
    }
    const DoubleInterval sum(-negative_lo, hi);
    const DoubleInterval tq = DoubleInterval(o.reward_lo[i], up.reward[static_cast<Eigen::Index>(i)]) + gamma * sum;
    worst = std::max({worst, (tq - q[i]).upper(), (q[i] - tq).upper()});
  }
  return worst;
}

}  // namespace ttql
