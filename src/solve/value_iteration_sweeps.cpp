#include "ttql/solve/value_iteration_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ttql/core/errors.hpp"
#include "ttql/core/rounding.hpp"

namespace ttql {

DoubleSweeps::DoubleSweeps(const Mdp& m)
    : states_(m.states),
      actions_(m.actions),
      q_(m.pairs(), 0.0),
      q_next_(m.pairs(), 0.0),
      v_(m.states, 0.0),
      v_previous_(m.states, 0.0) {
  gamma_ = to_double_nearest(m.gamma);
  usable_ = gamma_ < 1 && m.states <= std::numeric_limits<std::uint32_t>::max();
  reward_.reserve(m.pairs());
  probability_.reserve(m.nonzeros());
  next_.reserve(m.nonzeros());
  row_start_.reserve(m.pairs() + 1);
  double largest_reward = 0;
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    reward_.push_back(to_double_nearest(m.reward[i]));
    largest_reward = std::max(largest_reward, std::abs(reward_.back()));
    row_start_.push_back(next_.size());
    for (const auto& t : m.rows[i]) {
      next_.push_back(static_cast<std::uint32_t>(t.next));
      probability_.push_back(to_double_nearest(t.probability));
    }
  }
  row_start_.push_back(next_.size());
  // |Q_k| <= ||r|| / (1 - gamma) in exact arithmetic; a margin of 2^23 below DBL_MAX for rounding
  usable_ = usable_ && std::isfinite(largest_reward) && largest_reward <= std::ldexp(1 - gamma_, 1000);
}

double DoubleSweeps::sweep() {
  double lowest = HUGE_VAL, highest = -HUGE_VAL;
  bool finite = true;
  for (std::size_t s = 0; s < states_; ++s) {
    const auto first = q_.begin() + static_cast<std::ptrdiff_t>(s * actions_);
    const double best = *std::max_element(first, first + static_cast<std::ptrdiff_t>(actions_));
    const double difference = best - v_previous_[s];
    finite = finite && std::isfinite(difference);
    lowest = std::min(lowest, difference);
    highest = std::max(highest, difference);
    v_[s] = best;
  }
  for (std::size_t i = 0; i < q_.size(); ++i) {
    double sum = 0;
    for (std::size_t k = row_start_[i]; k < row_start_[i + 1]; ++k) sum += probability_[k] * v_[next_[k]];
    q_next_[i] = reward_[i] + gamma_ * sum;
  }
  q_.swap(q_next_);
  v_.swap(v_previous_);
  return finite ? highest - lowest : std::numeric_limits<double>::quiet_NaN();
}

MpfrSweeps::Number MpfrSweeps::make() const {
  Number x;
  mpfr_set_prec(x.backend().data(), static_cast<mpfr_prec_t>(bits_));  // NaN at bits_ bits
  x.backend() = 0ul;                                                    // keeps the precision
  return x;
}

MpfrSweeps::MpfrSweeps(const Mdp& m, unsigned bits) : bits_(bits), states_(m.states), actions_(m.actions) {
  TTQL_EXPECT(bits >= 2, "MPFR needs at least 2 bits");
  for (Number* x : {&gamma_, &threshold_, &lowest_, &highest_, &difference_, &sum_, &product_}) *x = make();
  gamma_.backend() = m.gamma.backend().data();
  const Number zero = make();
  reward_.assign(m.pairs(), zero);
  probability_.assign(m.nonzeros(), zero);
  next_.reserve(m.nonzeros());
  row_start_.reserve(m.pairs() + 1);
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    reward_[i].backend() = m.reward[i].backend().data();
    row_start_.push_back(next_.size());
    for (const auto& t : m.rows[i]) {
      const Rational p = t.probability.value();
      probability_[next_.size()].backend() = p.backend().data();
      next_.push_back(t.next);
    }
  }
  row_start_.push_back(next_.size());
  q_.assign(m.pairs(), zero);
  q_next_.assign(m.pairs(), zero);
  v_.assign(m.states, zero);
  v_previous_.assign(m.states, zero);
}

void MpfrSweeps::start_from(const std::vector<double>& q) {
  TTQL_EXPECT(q.size() == q_.size(), "one value per (s, a)");
  for (std::size_t i = 0; i < q.size(); ++i) q_[i].backend() = q[i];
  for (std::size_t s = 0; s < states_; ++s) {
    const auto first = q.begin() + static_cast<std::ptrdiff_t>(s * actions_);
    v_previous_[s].backend() = *std::max_element(first, first + static_cast<std::ptrdiff_t>(actions_));
  }
}

bool MpfrSweeps::sweep_and_compare(const Rational& threshold) {
  threshold_.backend() = threshold.backend().data();
  for (std::size_t s = 0; s < states_; ++s) {
    const Number* best = &q_[s * actions_];
    for (std::size_t a = 1; a < actions_; ++a)
      if (q_[s * actions_ + a] > *best) best = &q_[s * actions_ + a];
    v_[s].backend() = best->backend();  // same precision: a plain copy
    eval_subtract(difference_.backend(), v_[s].backend(), v_previous_[s].backend());
    if (s == 0 || difference_ < lowest_) lowest_.backend() = difference_.backend();
    if (s == 0 || difference_ > highest_) highest_.backend() = difference_.backend();
  }
  eval_subtract(difference_.backend(), highest_.backend(), lowest_.backend());  // the span
  for (std::size_t i = 0; i < q_.size(); ++i) {
    sum_.backend() = 0ul;
    for (std::size_t k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      eval_multiply(product_.backend(), probability_[k].backend(), v_[next_[k]].backend());  // mul + add beats fma here
      eval_add(sum_.backend(), product_.backend());
    }
    eval_multiply(product_.backend(), gamma_.backend(), sum_.backend());
    eval_add(q_next_[i].backend(), reward_[i].backend(), product_.backend());
  }
  q_.swap(q_next_);
  v_.swap(v_previous_);
  return difference_ <= threshold_;
}

std::vector<Rational> MpfrSweeps::exact_q() const {
  std::vector<Rational> out(q_.size());
  for (std::size_t i = 0; i < q_.size(); ++i) mpfr_get_q(out[i].backend().data(), q_[i].backend().data());
  return out;
}

unsigned MpfrSweeps::iterate_precision() const {
  mpfr_prec_t lowest = static_cast<mpfr_prec_t>(bits_), highest = lowest;
  for (const auto* numbers : {&q_, &q_next_, &v_, &v_previous_})
    for (const Number& x : *numbers) {
      lowest = std::min(lowest, mpfr_get_prec(x.backend().data()));
      highest = std::max(highest, mpfr_get_prec(x.backend().data()));
    }
  return lowest == highest ? static_cast<unsigned>(lowest) : 0;
}

}  // namespace ttql
