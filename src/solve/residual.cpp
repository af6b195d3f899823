#include "ttql/solve/residual.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ttql/core/double_interval.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/rounding.hpp"

namespace ttql {

OutwardModel to_outward_model(const Mdp& m, long reward_scale) {
  OutwardModel o;
  o.reward_scale = reward_scale;
  o.states = m.states;
  o.actions = m.actions;
  o.reward_lo.resize(m.pairs());
  o.reward_hi.resize(m.pairs());
  o.row_start.reserve(m.pairs() + 1);
  o.next.reserve(m.nonzeros());
  o.p_lo.resize(m.nonzeros());
  o.p_hi.resize(m.nonzeros());
  std::vector<std::size_t> slow_rewards;                                    // left for the MPFR path
  std::vector<std::pair<std::size_t, const CompactRational*>> slow_probabilities;  // (slot, value)
  {
    // One rounding-mode switch for the whole pass; entries whose numerator or denominator
    // exceed 53 bits are converted afterwards by MPFR, outside this scope.
    UpwardRoundingScope upward;
    double n, d;
    // Reads the denominator in place: numerator()/denominator() would copy it per transition.
    auto power_of_two = [](mpz_srcptr z) { return mpz_scan1(z, 0) + 1 == mpz_sizeinbase(z, 2); };
    for (std::size_t i = 0; i < m.pairs(); ++i) {
      if (reward_scale == 0 && exact_double_parts(m.reward[i], n, d)) {
        outward_from_parts(n, d, power_of_two(mpq_denref(m.reward[i].backend().data())), o.reward_lo[i], o.reward_hi[i]);
      } else {
        slow_rewards.push_back(i);
      }
      o.row_start.push_back(o.next.size());
      for (const auto& t : m.rows[i]) {
        const std::size_t k = o.next.size();
        o.next.push_back(t.next);
        if (exact_double_parts(t.probability, n, d)) {
          outward_from_parts(n, d, denominator_is_power_of_two(t.probability), o.p_lo[k], o.p_hi[k]);
        } else {
          slow_probabilities.emplace_back(k, &t.probability);
        }
      }
    }
  }
  o.row_start.push_back(o.next.size());
  for (std::size_t i : slow_rewards) {
    o.reward_lo[i] = to_double_down(m.reward[i], reward_scale);
    o.reward_hi[i] = to_double_up(m.reward[i], reward_scale);
  }
  for (const auto& [k, x] : slow_probabilities) {
    const Rational value = x->value();
    o.p_lo[k] = to_double_down(value);
    o.p_hi[k] = to_double_up(value);
  }
  o.gamma_lo = to_double_down(m.gamma);
  o.gamma_hi = to_double_up(m.gamma);
  return o;
}

double residual_upper_bound(const OutwardModel& o, const std::vector<double>& q) {
  TTQL_EXPECT(q.size() == o.states * o.actions, "one Q entry per (s, a)");
  for (double x : q)
    if (!std::isfinite(x)) throw std::domain_error("residual_upper_bound: non-finite Q entry");
  // max is exact in floating point, so v needs no rounding.
  std::vector<double> v(o.states);
  for (std::size_t s = 0; s < o.states; ++s)
    v[s] = *std::max_element(q.begin() + static_cast<std::ptrdiff_t>(s * o.actions),
                             q.begin() + static_cast<std::ptrdiff_t>((s + 1) * o.actions));
  const DoubleIntervalScope upward;
  const DoubleInterval gamma(o.gamma_lo, o.gamma_hi);
  double worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    DoubleInterval sum(0.0);
    for (std::size_t k = o.row_start[i]; k < o.row_start[i + 1]; ++k) sum += DoubleInterval(o.p_lo[k], o.p_hi[k]) * v[o.next[k]];
    const DoubleInterval tq = DoubleInterval(o.reward_lo[i], o.reward_hi[i]) + gamma * sum;
    worst = std::max({worst, (tq - q[i]).upper(), (q[i] - tq).upper()});
  }
  return worst;
}

}  // namespace ttql
