// The reference value iteration (doubles, then MPFR) against exact oracles: hand-solved Q*,
// the naive exact Bellman operator, and the agreement check that must fail loudly.
#include <catch2/catch.hpp>
#include <random>

#include "test_support.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/pipeline/reference_checks.hpp"
#include "ttql/solve/exact_solver.hpp"
#include "ttql/solve/qstar.hpp"
#include "ttql/solve/value_iteration.hpp"
#include "ttql/solve/value_iteration_sweeps.hpp"

using namespace ttql;
using test::Q;

namespace {
Mdp hand_target() {  // Q* = [[9/4, 393/380], [393/380, 131/76]]
  return test::make_mdp(2, 2, Q("3/5"), {Q("9/10"), 0, 0, Q("1/2")},
                        {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("3/5")}, {1, Q("2/5")}}});
}
const std::vector<Rational> kHandTargetQ{Q("9/4"), Q("393/380"), Q("393/380"), Q("131/76")};

// Every enclosure is Q_k + [lower, upper], contains Q*, and [lower, upper] is the range of
// T Q_k - Q_k by the naive exact Bellman operator of the tests (not the reference's), over 1 - gamma.
void check_claim(const Mdp& m, const ValueIterationResult& vi, const std::vector<Rational>& exact) {
  REQUIRE(vi.iterate.size() == exact.size());
  const std::vector<Rational> tq = test::naive_bellman(m, vi.iterate);
  Rational lowest = tq[0] - vi.iterate[0], highest = lowest;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    INFO("entry " << i);
    CHECK(vi.enclosure(i).contains(exact[i]));
    CHECK(vi.enclosure(i).hi - vi.enclosure(i).lo == 2 * vi.radius);
    lowest = std::min(lowest, Rational(tq[i] - vi.iterate[i]));
    highest = std::max(highest, Rational(tq[i] - vi.iterate[i]));
  }
  CHECK(vi.lower == lowest / (1 - m.gamma));
  CHECK(vi.upper == highest / (1 - m.gamma));
  CHECK(vi.radius == (highest - lowest) / (2 * (1 - m.gamma)));
}
}  // namespace

TEST_CASE("the reference on a hand-solved MDP: doubles suffice, and the enclosure holds Q* with the radius it claims") {
  const Mdp m = hand_target();
  const ValueIterationResult vi = value_iteration_reference(m, 113, Q("1/1000000"), 1000);
  CHECK(vi.width_reached);
  CHECK(vi.method() == "double-value-iteration");
  CHECK(vi.precision_bits == 53);
  CHECK(vi.mpfr_iterations == 0);
  CHECK(2 * vi.radius <= Q("1/1000000"));
  CHECK(vi.radius > 0);  // 393/380 is no double: the claim is an enclosure, not a point
  check_claim(m, vi, kHandTargetQ);
}

TEST_CASE("where T Q_k - Q_k is constant, the enclosure is Q* itself, of radius 0") {
  // one state, r = 1, gamma = 1/2: Q_k = 2 - 2^(1-k), T Q_k - Q_k = 2^-k at every entry, so
  // Q_k + 2^-k / (1 - gamma) = 2 = Q*; the span-free bound ||T Q - Q|| / (1 - gamma) would be 2^(1-k)
  const Mdp m = test::make_mdp(1, 1, Q("1/2"), {1}, {{{0, 1}}});
  const ValueIterationResult vi = value_iteration_reference(m, 113, Q("1/1000000"), 1000);
  CHECK(vi.width_reached);
  CHECK(vi.radius == 0);
  CHECK(vi.enclosure(0).lo == 2);
  CHECK(vi.enclosure(0).hi == 2);
  check_claim(m, vi, {Rational(2)});
}

TEST_CASE("a width below the double rounding floor continues in MPFR from the double iterate") {
  const Mdp m = hand_target();
  const Rational width = Q("1/1000000000000000000000000");  // 1e-24; doubles stall near 1e-16
  const std::uint64_t needed = value_iteration_iterations_needed(m, 113, width);
  const ValueIterationResult vi = value_iteration_reference(m, 113, width, static_cast<int>(needed + needed / 10 + 20));
  CHECK(vi.width_reached);
  CHECK(vi.method() == "double-then-mpfr-value-iteration");
  CHECK(vi.precision_bits == 113);
  CHECK(vi.mpfr_iterations > 0);
  CHECK(vi.mpfr_iterations < vi.iterations);
  CHECK(2 * vi.radius <= width);
  check_claim(m, vi, kHandTargetQ);
}

TEST_CASE("where doubles cannot hold the iterates, the reference runs in MPFR only and still encloses Q*") {
  SECTION("rewards beyond double range") {
    Mdp m = hand_target();
    for (auto& r : m.reward.edit()) r *= Rational("1" + std::string(400, '0'));
    std::vector<Rational> exact = kHandTargetQ;
    for (auto& q : exact) q *= Rational("1" + std::string(400, '0'));
    const ValueIterationResult vi = value_iteration_reference(m, 113, Rational("1" + std::string(380, '0')), 2000);
    CHECK(vi.method() == "mpfr-value-iteration");
    CHECK(vi.width_reached);
    check_claim(m, vi, exact);
  }
  SECTION("gamma whose nearest double is 1") {
    // two absorbing states with rewards 1 and 0: Q* = (1 / (1 - gamma), 0)
    const Mdp m = test::make_mdp(2, 1, Q("19999999999999999/20000000000000000"), {1, 0}, {{{0, 1}}, {{1, 1}}});
    const ValueIterationResult vi = value_iteration_reference(m, 113, Q("1/1000000"), 50);
    CHECK(vi.method() == "mpfr-value-iteration");
    CHECK_FALSE(vi.width_reached);  // 50 sweeps of 2e16: far from the width, but rigorous
    check_claim(m, vi, {1 / (1 - m.gamma), 0});
  }
}

TEST_CASE("the MPFR sweeps keep every number at the precision asked for") {
  const Mdp m = hand_target();
  for (unsigned bits : {24u, 113u, 300u}) {
    MpfrSweeps sweeps(m, bits);
    sweeps.start_from({0.5, 1.0 / 3, 2.0, -1e300});
    for (int k = 0; k < 5; ++k) sweeps.sweep_and_compare(Q("1/1000"));
    INFO(bits);
    CHECK(sweeps.iterate_precision() == bits);
  }
}

TEST_CASE("double and MPFR sweeps agree with the exact Bellman operator to their rounding") {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Mdp m = test::random_mdp(rng, 1 + rng() % 6, 1 + rng() % 3, true);
    DoubleSweeps doubles(m);
    MpfrSweeps precise(m, 200);
    std::vector<Rational> exact(m.pairs(), 0);
    for (int k = 0; k < 4; ++k) {
      doubles.sweep();
      precise.sweep_and_compare(0);
      exact = test::naive_bellman(m, exact);
    }
    const std::vector<Rational> mp = precise.exact_q();
    for (std::size_t i = 0; i < exact.size(); ++i) {
      CHECK(abs(Rational(doubles.q()[i]) - exact[i]) <= Q("1/1000000000000"));
      CHECK(abs(mp[i] - exact[i]) <= Q("1/1000000000000000000000000000000000000000000000000"));
    }
  }
}

TEST_CASE("the agreement check fails loudly when the certified Q* is wrong") {
  const Mdp m = hand_target();
  const ValueIterationResult vi = value_iteration_reference(m, 113, Q("1/1000000"), 1000);
  QStarCertificate right;
  right.q_hat_rational = kHandTargetQ;
  right.radius = Q("1/1000000000");
  CHECK_NOTHROW(check_reference_agrees(vi, right, m.actions, "target"));

  QStarCertificate shifted = right;  // an enclosure mode certificate off by 1e-5 at (1, 0)
  shifted.q_hat_rational[2] += Q("1/100000");
  CHECK_THROWS_WITH(check_reference_agrees(vi, shifted, m.actions, "target"),
                    Catch::Contains("disagrees with the certified Q* of the target at (s,a) = (1,0)"));
  CHECK_THROWS_AS(check_reference_agrees(vi, shifted, m.actions, "target"), ConsistencyError);

  QStarCertificate exact = right;  // an exact certificate whose Q* is wrong by 1e-5
  exact.exact_q = kHandTargetQ;
  (*exact.exact_q)[3] -= Q("1/100000");
  CHECK_THROWS_WITH(check_reference_agrees(vi, exact, m.actions, "source"),
                    Catch::Contains("the source at (s,a) = (1,1)"));
}

TEST_CASE("the agreement check is exactly interval intersection and containment, up to the touching endpoints") {
  const Mdp m = hand_target();
  const ValueIterationResult vi = value_iteration_reference(m, 113, Q("1/1000000"), 1000);
  REQUIRE(vi.upper > vi.lower);
  const Rational r = Q("1/1000000000");
  for (int side : {-1, 1}) {
    for (const Rational& nudge : {Rational(0), Q("1/1000000000000000000000000000000")}) {
      // a certified enclosure q_hat +- r that touches the reference's at (1, 1), or misses it by nudge
      QStarCertificate enclosed;
      for (std::size_t i = 0; i < 4; ++i) enclosed.q_hat_rational.push_back(vi.iterate[i] + (vi.lower + vi.upper) / 2);
      enclosed.radius = r;
      const Rational edge = side > 0 ? vi.upper + r + nudge : vi.lower - r - nudge;
      enclosed.q_hat_rational[3] = vi.iterate[3] + edge;
      const bool meets = vi.enclosure(3).intersects(enclosed.enclosure(3));
      INFO("side " << side << " nudge " << nudge);
      CHECK(meets == (nudge == 0));
      if (meets) CHECK_NOTHROW(check_reference_agrees(vi, enclosed, m.actions, "target"));
      else CHECK_THROWS_AS(check_reference_agrees(vi, enclosed, m.actions, "target"), ConsistencyError);
      // an exact Q* on the reference's endpoint, or just past it
      QStarCertificate exact = enclosed;
      exact.exact_q = enclosed.q_hat_rational;
      for (std::size_t i = 0; i < 4; ++i) (*exact.exact_q)[i] = vi.iterate[i] + (vi.lower + vi.upper) / 2;
      (*exact.exact_q)[3] = vi.iterate[3] + (side > 0 ? vi.upper + nudge : vi.lower - nudge);
      CHECK(vi.enclosure(3).contains((*exact.exact_q)[3]) == (nudge == 0));
      if (nudge == 0) CHECK_NOTHROW(check_reference_agrees(vi, exact, m.actions, "source"));
      else CHECK_THROWS_AS(check_reference_agrees(vi, exact, m.actions, "source"), ConsistencyError);
    }
  }
}
