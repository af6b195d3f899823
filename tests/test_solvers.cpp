// Q* solvers against exact oracles: hand-solved MDPs and the naive exact Bellman operator.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include "test_support.hpp"
#include "ttql/solve/double_solver.hpp"
#include "ttql/solve/exact_solver.hpp"
#include "ttql/solve/qstar.hpp"
#include "ttql/solve/residual.hpp"
#include "ttql/solve/value_iteration.hpp"

using namespace ttql;
using test::Q;

namespace {
Mdp hand_source() {  // solved by hand in docs/input-format.md: Q* = [[2, 2/3], [2/3, 4/3]]
  return test::make_mdp(2, 2, Q("1/2"), {1, 0, 0, Q("1/2")},
                        {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("1/2")}, {1, Q("1/2")}}});
}
Mdp hand_target() {  // Q* = [[9/4, 393/380], [393/380, 131/76]]
  return test::make_mdp(2, 2, Q("3/5"), {Q("9/10"), 0, 0, Q("1/2")},
                        {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("3/5")}, {1, Q("2/5")}}});
}
}  // namespace

TEST_CASE("one state has Q*(a) = r(a) + gamma max r / (1 - gamma)") {
  Mdp m = test::make_mdp(1, 3, Q("9/10"), {Q("1/3"), 1, Q("-2")}, {{{0, 1}}, {{0, 1}}, {{0, 1}}});
  ExactSolution sol = solve_exact(m, {0});
  const Rational v = Rational(1) / (1 - Q("9/10"));  // max r = 1
  CHECK(sol.q[0] == Q("1/3") + Q("9/10") * v);
  CHECK(sol.q[1] == v);
  CHECK(sol.q[2] == Q("-2") + Q("9/10") * v);
  CHECK(sol.policy == std::vector<std::size_t>{1});
  CHECK(sol.evaluations == 2);  // one improvement from the bad start policy
}

TEST_CASE("the hand-solved pair has the hand-computed Q*") {
  ExactSolution s = solve_exact(hand_source(), {1, 0});  // deliberately non-optimal start
  CHECK(s.q == std::vector<Rational>{2, Q("2/3"), Q("2/3"), Q("4/3")});
  CHECK(s.policy == std::vector<std::size_t>{0, 1});
  ExactSolution t = solve_exact(hand_target(), {0, 0});
  CHECK(t.q == std::vector<Rational>{Q("9/4"), Q("393/380"), Q("393/380"), Q("131/76")});
}

TEST_CASE("ties resolve to the smallest optimal action") {
  Mdp m = test::make_mdp(1, 2, Q("1/2"), {1, 1}, {{{0, 1}}, {{0, 1}}});
  CHECK(solve_exact(m, {1}).policy == std::vector<std::size_t>{0});
}

TEST_CASE("exact mode solves random MDPs so that T q = q exactly by an independent oracle") {
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 60; ++trial) {
    Mdp m = test::random_mdp(rng, 1 + rng() % 8, 1 + rng() % 4, trial % 2 == 0);
    DoubleSolution d = policy_iteration_double(to_double_model(m));
    ExactSolution e = solve_exact(m, d.policy);
    REQUIRE(test::naive_bellman(m, e.q) == e.q);
    // from the worst start too
    REQUIRE(solve_exact(m, std::vector<std::size_t>(m.states, 0)).q == e.q);
  }
}

TEST_CASE("every certification route encloses the exact Q*") {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 40; ++trial) {
    Mdp m = test::random_mdp(rng, 1 + rng() % 7, 1 + rng() % 3, true);
    const std::vector<Rational> exact = solve_exact(m, std::vector<std::size_t>(m.states, 0)).q;
    QStarCertificate enclose = certify_qstar(m, SolveMode::enclose);
    QStarCertificate rounded = certify_qstar(m, SolveMode::exact, 0);  // forces the residual witness
    QStarCertificate full = certify_qstar(m, SolveMode::exact);
    ValueIterationResult vi = value_iteration_reference(m, 96, Rational(1, 1000000), 100000);
    REQUIRE(vi.width_reached);
    REQUIRE(full.exact_witness());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      REQUIRE(enclose.enclosure(i).contains(exact[i]));
      REQUIRE(rounded.enclosure(i).contains(exact[i]));
      REQUIRE(full.enclosure(i).is_point());
      REQUIRE(full.enclosure(i).lo == exact[i]);
      REQUIRE(vi.enclosure(i).contains(exact[i]));
      REQUIRE(vi.enclosure(i).hi - vi.enclosure(i).lo <= Rational(1, 1000000));
    }
    // the enclosure's radius is its residual bound over 1 - gamma, and is tight
    REQUIRE(enclose.radius == enclose.residual_bound / (1 - m.gamma));
    REQUIRE(enclose.radius < Rational(1, 1000000000));
    REQUIRE(rounded.radius < Rational("1/100000000000000"));
  }
}

TEST_CASE("the reference value iteration that runs out of iterations is still rigorous") {
  Mdp m = hand_target();
  ValueIterationResult vi = value_iteration_reference(m, 64, Rational(1, 1000000000), 3);
  CHECK_FALSE(vi.width_reached);
  const std::vector<Rational> exact{Q("9/4"), Q("393/380"), Q("393/380"), Q("131/76")};
  for (std::size_t i = 0; i < 4; ++i) CHECK(vi.enclosure(i).contains(exact[i]));
}

TEST_CASE("gamma 0 makes Q* the reward") {
  Mdp m = test::make_mdp(2, 1, 0, {Q("1/7"), Q("-3")}, {{{1, 1}}, {{0, 1}}});
  QStarCertificate c = certify_qstar(m, SolveMode::enclose);
  CHECK(c.enclosure(0).contains(Q("1/7")));
  CHECK(c.enclosure(1).contains(Q("-3")));
  CHECK(certify_qstar(m, SolveMode::exact).enclosure(0).lo == Q("1/7"));
}

TEST_CASE("rewards far outside double range: enclosure mode scales them exactly and contains Q*") {
  std::mt19937_64 rng(17);
  for (const char* factor : {"1e400", "1e-400", "9e307", "1e-320"}) {
    for (int trial = 0; trial < 10; ++trial) {
      Mdp m = test::random_mdp(rng, 1 + rng() % 6, 1 + rng() % 3, trial % 2 == 0);
      std::string why;
      for (auto& r : m.reward.edit()) r *= test::Q(factor == std::string("9e307") ? "9" + std::string(307, '0')
                                             : factor == std::string("1e400") ? "1" + std::string(400, '0')
                                             : factor == std::string("1e-400") ? "1/1" + std::string(400, '0')
                                                                               : "1/1" + std::string(320, '0'));
      const std::vector<Rational> exact = solve_exact(m, std::vector<std::size_t>(m.states, 0)).q;
      const QStarCertificate c = certify_qstar(m, SolveMode::enclose);
      INFO(factor << " trial " << trial);
      for (std::size_t i = 0; i < exact.size(); ++i) REQUIRE(c.enclosure(i).contains(exact[i]));
      // not merely rigorous but tight: radius a tiny fraction of max |Q*| (or 0)
      Rational largest = 0;
      for (const auto& x : exact) largest = std::max(largest, Rational(abs(x)));
      CHECK(c.radius <= largest / 1000000000);
    }
  }
}

TEST_CASE("gamma whose nearest double is 1: every mode certifies Q* = r / (1 - gamma)") {
  // 0.99999999999999995 and 0.9999999999999999
  for (const char* g : {"19999999999999999/20000000000000000", "9999999999999999/10000000000000000"}) {
    Mdp m = test::make_mdp(1, 1, Q(g), {1}, {{{0, 1}}});
    const Rational exact = 1 / (1 - m.gamma);
    for (SolveMode mode : {SolveMode::exact, SolveMode::enclose, SolveMode::automatic}) {
      INFO(g << " mode " << static_cast<int>(mode));
      const QStarCertificate c = certify_qstar(m, mode);  // once: "sparse LU failed"
      CHECK(c.enclosure(0).contains(exact));
      if (mode != SolveMode::enclose) CHECK(c.enclosure(0).is_point());
    }
  }
}

TEST_CASE("the predicted value-iteration count is ln(width (1-gamma) / (2 ||r||)) / ln gamma, and suffices") {
  // 1 state, r = 1: the formula by hand, in doubles
  for (const char* g : {"1/2", "9/10", "999/1000", "999999/1000000"}) {
    Mdp m = test::make_mdp(1, 1, Q(g), {1}, {{{0, 1}}});
    const double gamma = Q(g).convert_to<double>();
    const double by_hand = std::ceil(std::log(1e-6 * (1 - gamma) / 2) / std::log1p(-(1 - gamma)));
    INFO(g);
    CHECK(std::abs(double(value_iteration_iterations_needed(m, 113, Rational(1, 1000000))) - by_hand) <= 1);
  }
  CHECK(value_iteration_iterations_needed(test::make_mdp(1, 1, Q("9/10"), {0}, {{{0, 1}}}), 113, Rational(1, 1000000)) == 1);
  CHECK(value_iteration_iterations_needed(test::make_mdp(1, 1, 0, {5}, {{{0, 1}}}), 113, Rational(1, 1000000)) == 1);
  // a width below the rounding floor: the count that reaches the floor, not infinity
  Mdp huge = test::make_mdp(1, 1, Q("1/2"), {test::Q("9" + std::string(307, '0'))}, {{{0, 1}}});
  CHECK(value_iteration_iterations_needed(huge, 113, Rational(1, 1000000)) < 200);
  // on random MDPs the run meets the width within the prediction plus its margin
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    Mdp m = test::random_mdp(rng, 1 + rng() % 7, 1 + rng() % 3, true);
    const std::uint64_t needed = value_iteration_iterations_needed(m, 113, Rational(1, 1000000));
    ValueIterationResult vi = value_iteration_reference(m, 113, Rational(1, 1000000), static_cast<int>(needed + needed / 10 + 20));
    INFO("trial " << trial << " needed " << needed << " ran " << vi.iterations);
    CHECK(vi.width_reached);
  }
}

TEST_CASE("policy iteration past the sparse-LU size (BiCGSTAB) has a tiny exact residual, diagonals first, last and inside rows") {
  // 5000 states: action 0 moves to s-1, s, s+1 (wrapping, so row 0 starts with its diagonal and
  // row S-1 ends with it), action 1 stays with 1/5 and jumps to 7s+3 with 4/5. A misassembled
  // I - gamma P_pi would leave a residual of order 1; the oracle is the textbook backup in mpq.
  const std::size_t S = 5000;
  std::vector<Rational> reward;
  std::vector<std::vector<std::pair<std::size_t, Rational>>> rows;
  for (std::size_t s = 0; s < S; ++s) {
    std::vector<std::pair<std::size_t, Rational>> walk{{(s + S - 1) % S, Q("1/4")}, {s, Q("1/2")}, {(s + 1) % S, Q("1/4")}};
    std::sort(walk.begin(), walk.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::pair<std::size_t, Rational>> jump{{s, Q("1/5")}, {(7 * s + 3) % S, Q("4/5")}};
    std::sort(jump.begin(), jump.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    rows.push_back(walk);
    rows.push_back(jump);
    reward.push_back(Rational(static_cast<long>((s * 37) % 19), 7) - 1);
    reward.push_back(Rational(static_cast<long>((s * 53 + 5) % 23), 9) - 1);
  }
  const Mdp m = test::make_mdp(S, 2, Q("9/10"), reward, rows);
  const DoubleSolution sol = policy_iteration_double(to_double_model(m));
  std::vector<Rational> q(m.pairs());
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = Rational(sol.q[static_cast<Eigen::Index>(i)]);
  const std::vector<Rational> tq = test::naive_bellman(m, q);
  Rational residual = 0;
  for (std::size_t i = 0; i < q.size(); ++i) residual = std::max(residual, Rational(abs(tq[i] - q[i])));
  CHECK(residual < Rational(1, 1000000000));
  CHECK(sol.iterations > 1);  // the greedy start is not optimal everywhere
}

TEST_CASE("moving a double model hands its matrix over instead of copying it") {
  DoubleModel a = to_double_model(hand_source());
  const double* values = a.P.valuePtr();
  DoubleModel b(std::move(a));
  CHECK(b.P.valuePtr() == values);
  CHECK(b.P.nonZeros() == 5);
  DoubleModel c;
  c = std::move(b);
  CHECK(c.P.valuePtr() == values);
  OutwardModel o = to_outward_model(hand_source());
  const double* upper = o.upper.P.valuePtr();
  std::optional<OutwardModel> held;
  held = std::move(o);  // as certify_qstar holds it
  CHECK(held->upper.P.valuePtr() == upper);
}
