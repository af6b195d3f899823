// The reference value iteration's exact residual range: min and max of T q - q over all (s, a),
// in integers, for a dyadic q (a double or MPFR iterate). Its own code, apart from exact mode's
// row scaling and backup (exact_solver.cpp) and enclosure mode's outward rounding (residual.cpp),
// so that a bug in either shows as a disagreement (docs/method.md, "The reference").
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ttql/core/rational.hpp"
#include "ttql/mdp/mdp.hpp"

namespace ttql {

// min and max over (s, a) of (T q - q)(s, a), exactly.
struct ResidualRange {
  Rational lowest, highest;
};

// Each transition row over one common denominator, P(s,a,s') = num / den, stored contiguously:
// 64-bit numerators and denominators where the row's fit (one block for all rows, no GMP
// integer per transition), GMP integers for the rows that do not. Rows whose numerators fit
// 32 bits, against iterates that fit 62 bits over their common power of two (the usual case),
// take their dot products in 128-bit integers: exact, as each term is below 2^94 and a row has
// fewer than 2^32 terms.
class ExactResidualRows {
 public:
  // Keeps a reference to m (its rewards and gamma), which must outlive this object.
  explicit ExactResidualRows(const Mdp& m);
  // The exact range of T q - q, where (T q)(s,a) = r(s,a) + gamma sum_s' P(s,a,s') max_a' q(s',a').
  // Precondition: q.size() == m.pairs() and every q[i] is dyadic (its denominator a power of
  // two); throws std::logic_error otherwise (a bug of the caller, never a verdict).
  ResidualRange residual_range(const std::vector<Rational>& q) const;

 private:
  struct BigRow {
    Integer den;
    std::vector<Integer> num;  // aligned with the row's transitions
  };
  const Mdp& m_;
  std::vector<std::uint64_t> den_;         // per row; 0 marks a row kept in big_
  std::vector<std::uint8_t> narrow_;       // per row: every numerator below 2^32
  std::vector<std::uint64_t> num_;         // per transition (unused in big rows)
  std::vector<std::uint32_t> next_;        // per transition
  std::vector<std::size_t> row_start_;     // per row, into num_ / next_; size pairs + 1
  std::vector<std::size_t> big_slot_;      // per row, into big_ (rows with den_ == 0)
  std::vector<BigRow> big_;
};

}  // namespace ttql
