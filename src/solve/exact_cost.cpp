#include "ttql/solve/exact_cost.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ttql/core/rational.hpp"
#include "ttql/solve/exact_solver.hpp"

namespace ttql {
namespace {

std::size_t bits(const Integer& z) { return mpz_sizeinbase(z.backend().data(), 2); }
std::size_t bits(const Rational& x) {
  return mpz_sizeinbase(mpq_numref(x.backend().data()), 2) + mpz_sizeinbase(mpq_denref(x.backend().data()), 2);
}
constexpr std::size_t kBitsCap = 100000000;

}  // namespace

ExactCost predict_exact_cost(const Mdp& m) {
  ExactCost c;
  const std::size_t gamma_bits = std::max(mpz_sizeinbase(mpq_numref(m.gamma.backend().data()), 2),
                                          mpz_sizeinbase(mpq_denref(m.gamma.backend().data()), 2));
  std::size_t transitions = 0;
  Integer den;
  for (std::size_t i = 0; i < m.pairs() && c.entry_bits < kBitsCap; ++i) {
    den = 1;
    for (const auto& t : m.rows[i]) {
      if (t.probability.is_small()) {
        mpz_lcm_ui(den.backend().data(), den.backend().data(), t.probability.small_denominator());
      } else {
        mpz_lcm(den.backend().data(), den.backend().data(), mpq_denref(t.probability.big().backend().data()));
      }
      if (bits(den) > kBitsCap) break;
    }
    transitions += m.rows[i].size();
    c.entry_bits = std::max(c.entry_bits, gamma_bits + bits(den) + bits(m.reward[i]));
  }
  const double n = static_cast<double>(m.states), t = static_cast<double>(transitions);
  c.work = n * n * (n + t / std::max(n, 1.0)) * std::pow(static_cast<double>(c.entry_bits), 1.5);
  return c;
}

std::string auto_enclosure_reason(const Mdp& m, std::size_t auto_max_states) {
  std::ostringstream o;
  if (m.states > auto_max_states) {
    o << m.states << " states, above " << auto_max_states;
    return o.str();
  }
  const ExactCost c = predict_exact_cost(m);
  if (c.work <= kAutoExactMaxWork) return "";
  o << "exact mode's predicted work " << std::setprecision(2) << c.work << " (numbers of about " << c.entry_bits
    << " bits in the exact system) is above " << kAutoExactMaxWork;
  return o.str();
}

void check_exact_feasible(const Mdp& m) {
  if (m.states > kExactMaxStates)
    throw std::invalid_argument("exact mode supports at most " + std::to_string(kExactMaxStates) +
                                " states; use --mode enclose");
  const ExactCost c = predict_exact_cost(m);
  if (c.work > kExactMaxWork) {
    std::ostringstream o;
    o << "exact mode: the predicted work " << std::setprecision(2) << c.work << " (" << m.states
      << " states, numbers of about " << c.entry_bits << " bits in the exact system: gamma's, the rows' common "
      << "denominators' and the rewards' digits) is above the limit " << kExactMaxWork
      << " (about 10 minutes, docs/input-format.md); use --mode enclose or auto";
    throw std::invalid_argument(o.str());
  }
}

}  // namespace ttql
