// Jacobi value-iteration sweeps Q <- T Q in two arithmetics, doubles and Boost.Multiprecision's
// mpfr_float, both rounded to nearest. They only propose iterates: what makes an iterate a
// certified enclosure of Q* is its exact residual range (value_iteration.hpp), so no rounding error
// of a sweep needs a bound here (docs/method.md, "The reference").
#pragma once
#include <boost/multiprecision/mpfr.hpp>

#include <cstdint>
#include <vector>

#include "ttql/core/rational.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

// The MDP's data rounded to the nearest doubles, in compressed rows, and the iterate Q_k (Q_0 = 0).
class DoubleSweeps {
 public:
  explicit DoubleSweeps(const Mdp& m);
  // False when doubles cannot hold this MDP's iterates: a datum overflows, gamma rounds to 1,
  // or ||r|| / (1 - gamma) exceeds 2^1000 (then the caller iterates in MPFR only).
  bool usable() const { return usable_; }
  // One sweep Q_{k+1} = T Q_k. Returns the span max_s - min_s of v_k(s) - v_{k-1}(s),
  // v_k = max_a Q_k(s, a), v_{-1} = 0: in exact arithmetic it shrinks by at least gamma per
  // sweep, so when it stops shrinking, rounding has taken over. NaN or inf if an iterate left
  // double range.
  double sweep();
  const std::vector<double>& q() const { return q_; }

 private:
  std::size_t states_, actions_;
  double gamma_ = 0;
  std::vector<double> reward_, probability_;
  std::vector<std::uint32_t> next_;
  std::vector<std::size_t> row_start_;
  std::vector<double> q_, q_next_, v_, v_previous_;
  bool usable_ = true;
};

// The same in `bits`-bit mpfr_float numbers. Every number is created at `bits` and written only
// in place (the backends' eval_* functions), so no assignment can change a precision.
class MpfrSweeps {
 public:
  using Number = boost::multiprecision::mpfr_float;
  // Precondition: bits >= 2 (MPFR's minimum).
  MpfrSweeps(const Mdp& m, unsigned bits);
  // Q_k := q (exact when bits >= 53), and v_{k-1} := max_a q, so the next change is that of one sweep.
  void start_from(const std::vector<double>& q);
  // One sweep; returns whether the span of v_k - v_{k-1} (as DoubleSweeps::sweep) is at most
  // threshold (threshold rounded to `bits`).
  bool sweep_and_compare(const Rational& threshold);
  // Q_k, exactly (MPFR numbers are dyadic rationals).
  std::vector<Rational> exact_q() const;
  unsigned bits() const { return bits_; }
  // The precision of every iterate number, or 0 if they differ (a test that precisions stay explicit).
  unsigned iterate_precision() const;

 private:
  Number make() const;  // 0 at bits_
  unsigned bits_;
  std::size_t states_, actions_;
  Number gamma_, threshold_, lowest_, highest_, difference_, sum_, product_;
  std::vector<Number> reward_, probability_;
  std::vector<std::size_t> next_, row_start_;
  std::vector<Number> q_, q_next_, v_, v_previous_;
};

}  // namespace ttql
