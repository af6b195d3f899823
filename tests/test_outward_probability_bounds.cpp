// The residual bound's probability lower bounds p_lo, made observable: in these MDPs every
// double operation of residual_upper_bound is exact, and the sum it bounds cancels to 0, so
// a p_lo that is too high (a lost or misplaced inexact bit) gives a bound of 0 below the
// exact residual (no rounding slack elsewhere hides it).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "test_support.hpp"
#include "ttql/core/rounding.hpp"
#include "ttql/solve/residual.hpp"

using namespace ttql;
using test::Q;

namespace {

// `fillers` absorbing states with q = 0 (one stored probability each, so the probed row's
// slot is `fillers`), then state F with row {F+1: p, F+2: 1/2, F+3: 1/2 - p} (p <= 1/2), and
// absorbing F+1, F+2, F+3 with values x = sign 2^1000, y = -2 p_hi x and 0; gamma = 1/2.
// With q(F) = 0 = p_hi x + y/2 in doubles, the exact residual at F is |p - p_hi| 2^999 > 0:
// only p_lo, taken on the side where x's sign makes p_hi the wrong end, covers it.
Rational probe(const Rational& p, std::size_t fillers, int sign, std::size_t& slot) {
  const std::size_t F = fillers, S = F + 4;
  std::vector<std::vector<std::pair<std::size_t, Rational>>> rows;
  for (std::size_t s = 0; s < F; ++s) rows.push_back({{s, 1}});
  rows.push_back({{F + 1, p}, {F + 2, Q("1/2")}, {F + 3, Q("1/2") - p}});
  for (std::size_t s = F + 1; s < S; ++s) rows.push_back({{s, 1}});
  std::vector<Rational> reward(S, Rational(0));
  slot = F;
  const double p_hi = to_outward_model(test::make_mdp(S, 1, Q("1/2"), reward, rows)).upper.P.valuePtr()[slot];
  std::vector<double> q(S, 0.0);
  q[F + 1] = std::ldexp(static_cast<double>(sign), 1000);
  q[F + 2] = -2 * p_hi * q[F + 1];  // exact: a power-of-two scaling of a double
  for (std::size_t s = F + 1; s < S; ++s) reward[s] = Rational(q[s]) / 2;  // (1 - gamma) q: fixed points
  const Mdp m = test::make_mdp(S, 1, Q("1/2"), reward, rows);
  const OutwardModel o = to_outward_model(m);
  std::vector<Rational> q_exact(S);
  for (std::size_t s = 0; s < S; ++s) q_exact[s] = Rational(q[s]);
  const std::vector<Rational> tq = test::naive_bellman(m, q_exact);
  Rational exact = 0;
  for (std::size_t s = 0; s < S; ++s) exact = std::max(exact, Rational(abs(tq[s] - q_exact[s])));
  REQUIRE(exact > 0);  // p is not a double: the probe is not vacuous
  CHECK(Rational(o.p_lo(slot)) <= p);
  CHECK(Rational(o.upper.P.valuePtr()[slot]) >= p);
  return Rational(residual_upper_bound(o, q)) - exact;
}

}  // namespace

TEST_CASE("the residual bound uses p_lo, at every slot of the bit array, on both sides of x = 0") {
  const Integer two_to_68 = pow(Integer(2), 68);
  const Rational tiny = Rational(1) / Rational(pow(Integer(10), 400));
  // 1/3 and 2/7 on the two-double path; 70-bit denominators and 10^-400 (p_lo = 0) through
  // MPFR; 1/2 - 10^-400 has p_hi = 1/2 and p_lo its predecessor, one binade lower.
  const std::vector<Rational> probabilities{Q("1/3"), Q("2/7"), Rational(1) / (Rational(3) * Rational(two_to_68)), tiny,
                                            Q("1/2") - tiny, Rational(1) / Rational(Integer("9007199254740993"))};
  for (const Rational& p : probabilities)
    for (std::size_t fillers : {0, 1, 31, 32, 63, 64, 65, 127, 128, 200})
      for (int sign : {-1, 1}) {
        std::size_t slot = 0;
        INFO("p = " << to_rational_string(p) << ", slot " << fillers << ", sign " << sign);
        CHECK(probe(p, fillers, sign, slot) >= 0);
      }
}
