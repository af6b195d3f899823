#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "test_support.hpp"
#include "ttql/solve/exact_solver.hpp"
#include "ttql/solve/residual.hpp"
#include "ttql/core/rounding.hpp"

using namespace ttql;
using test::Q;

TEST_CASE("to_double_down/up bracket the exact rational") {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 5000; ++i) {
    Rational x(static_cast<long>(rng() % 2000001) - 1000000, static_cast<long>(rng() % 999983 + 1));
    canonicalize(x);
    double lo = to_double_down(x), hi = to_double_up(x);
    REQUIRE(Rational(lo) <= x);
    REQUIRE(Rational(hi) >= x);
    REQUIRE(std::nextafter(lo, INFINITY) >= hi);  // adjacent or equal
  }
  CHECK(to_double_down(Rational(1, 10)) < to_double_up(Rational(1, 10)));
  CHECK(to_double_down(Rational(1, 4)) == to_double_up(Rational(1, 4)));
}

TEST_CASE("the upward-rounding layer rounds both ways so 40 + 0.01 is not a point") {
  volatile double a = 40, b = to_double_up(Rational(1, 100));
  UpwardRoundingScope up;
  double hi = add_up(a, b), lo = add_down(a, b);
  CHECK(lo < hi);
  CHECK(Rational(hi) >= Rational(40) + Rational(b));
  CHECK(Rational(lo) <= Rational(40) + Rational(b));
}

TEST_CASE("the outward-rounded residual bounds the exact residual of a double Q") {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    Mdp m = test::random_mdp(rng, 1 + rng() % 6, 1 + rng() % 4, true);
    std::vector<double> q(m.pairs());
    std::vector<Rational> q_exact(m.pairs());
    for (std::size_t i = 0; i < q.size(); ++i) {
      q[i] = static_cast<double>(static_cast<long>(rng() % 20001) - 10000) / 37.0;
      q_exact[i] = Rational(q[i]);
    }
    const double bound = residual_upper_bound(to_outward_model(m), q);
    // oracle: the naive exact backup of the same dyadic q
    std::vector<Rational> tq = test::naive_bellman(m, q_exact);
    Rational exact = 0;
    for (std::size_t i = 0; i < q.size(); ++i) exact = std::max(exact, Rational(abs(tq[i] - q_exact[i])));
    REQUIRE(Rational(bound) >= exact);
    REQUIRE(Rational(bound) <= exact * (1 + Rational(1, 1000000)) + Rational(1, 1000000000));  // and is tight
    REQUIRE(bellman_residual_exact(m, scale_rows(m), q_exact) == exact);
  }
}

TEST_CASE("the outward model brackets every probability, and p_lo equals p_hi exactly where p is a double") {
  // Short decimals, dyadic values, a 70-bit denominator and a probability far below the
  // smallest double (both through MPFR), in one row each; each row sums to 1.
  const Rational big_den = Rational(1) / (Rational(3) * Rational(pow(Integer(2), 68)));
  const Rational tiny = Rational(1) / Rational(pow(Integer(10), 400));
  const Mdp m = test::make_mdp(2, 1, Q("1/2"), {0, 1},
                               {{{0, Q("1/10")}, {1, Q("9/10")}}, {{0, big_den + tiny}, {1, 1 - big_den - tiny}}});
  const Mdp halves = test::make_mdp(2, 1, Q("1/2"), {0, 1}, {{{0, Q("1/4")}, {1, Q("3/4")}}, {{0, tiny}, {1, 1 - tiny}}});
  for (const Mdp* mdp : {&m, &halves}) {
    const OutwardModel o = to_outward_model(*mdp);
    std::size_t k = 0;
    for (const auto& row : mdp->rows)
      for (const auto& t : row) {
        const Rational p = t.probability.value();
        const double lo = o.p_lo(k), hi = o.upper.P.valuePtr()[k];
        REQUIRE(Rational(lo) <= p);
        REQUIRE(Rational(hi) >= p);
        CHECK((lo == hi) == (Rational(hi) == p));
        CHECK((lo == hi || std::nextafter(lo, 1.0) == hi));
        ++k;
      }
  }
  CHECK(to_outward_model(halves).p_lo(2) == 0.0);  // 10^-400 rounds down to 0 and up to the least subnormal
}

TEST_CASE("outward_from_parts gives adjacent bounds that bracket the rational") {
  std::mt19937_64 rng(5);
  UpwardRoundingScope up;
  for (int i = 0; i < 20000; ++i) {
    const long num = static_cast<long>(rng() % 2000001) - 1000000;
    const long den = static_cast<long>(rng() % 1000000) + 1;
    Rational x(num, den);
    canonicalize(x);
    if (x == 0) continue;
    double n, d, lo, hi;
    REQUIRE(exact_double_parts(x, n, d));
    const bool pow2 = mpz_scan1(mpq_denref(x.backend().data()), 0) + 1 == mpz_sizeinbase(mpq_denref(x.backend().data()), 2);
    outward_from_parts(n, d, pow2, lo, hi);
    REQUIRE(Rational(lo) <= x);
    REQUIRE(Rational(hi) >= x);
    REQUIRE(lo == to_double_down(x));
    REQUIRE(hi == to_double_up(x));
  }
}
