// The transfer rules of the runs against hand-worked and exact-rational oracles: a two-state
// run worked by hand (every rule's decision at n = 0, 1, 2 and the errors it leads to), and
// a stochastic run replayed in exact rationals from the same draws.
#include <catch2/catch.hpp>

#include <cmath>

#include "test_support.hpp"
#include "ttql/results/safe_condition.hpp"
#include "ttql/solve/qstar.hpp"
#include "ttql/sim/run.hpp"
#include "ttql/sim/simulation.hpp"

using namespace ttql;
using test::Q;

namespace {
// s0 -> s1 with reward 1, s1 -> s0 with reward 0, one action, gamma = 1/2: Q* = (4/3, 2/3)
// (Q0 = 1 + Q1/2, Q1 = Q0/2). Deterministic, so every run is the hand computation below.
Mdp swap_mdp() { return test::make_mdp(2, 1, Q("1/2"), {1, 0}, {{{1, 1}}, {{0, 1}}}); }

std::vector<double> doubles(const std::vector<Rational>& v) {
  std::vector<double> d;
  for (const auto& x : v) d.push_back(x.convert_to<double>());
  return d;
}

std::vector<StepRecord> swap_run(TargetRule rule, const std::vector<double>& q_source) {
  const Mdp m = swap_mdp();
  const SimModel sim = make_sim_model(m);
  RunConfig c;
  c.steps = 3;
  c.rule = rule;
  c.q0 = {0, 0};
  c.q_source = &q_source;
  return run_ttql(sim, qstar_bounds(certify_qstar(m, SolveMode::exact)), c, mnbe(sim, q_source));
}

std::vector<bool> decisions(const std::vector<StepRecord>& rec) { return {rec[0].transferred, rec[1].transferred, rec[2].transferred}; }
}  // namespace

TEST_CASE("every rule decides the hand-worked two-state run as worked by hand") {
  // Source A = Q* + (3/2, 3/2) = (17/6, 13/6): Delta = 3/2, MNBE(Q_A) = (1 - 1/2) 3/2 = 3/4.
  const std::vector<double> a = doubles({Q("17/6"), Q("13/6")});
  // Q_0 = 0: E_0 = 4/3, MNBE(Q_0) = 1 (|0 - 1| at s0).
  // no-safe: Q_1 = r + Q_A(s')/2 = (25/12, 17/12) = Q_2 (a fixed target), E_1 = E_2 = 3/4;
  // beta_0 = (3/2)/(4/3) = 9/8, beta_1 = beta_2 = 2: every transfer has beta > 1.
  const auto no_safe = swap_run(TargetRule::no_safe, a);
  CHECK(decisions(no_safe) == std::vector<bool>{true, true, true});
  CHECK(no_safe[1].error.upper == Approx(0.75).epsilon(1e-12));
  CHECK(no_safe[2].error.upper == Approx(0.75).epsilon(1e-12));
  CHECK(no_safe[0].beta_lower > 1.124);
  CHECK(no_safe[0].beta_upper < 1.126);
  CHECK(no_safe[1].beta_lower > 1.99);
  CHECK(count_transfers(no_safe).transfers == 3);
  CHECK(count_transfers(no_safe).beta_above_1 == 3);
  // mnbe-safe: 3/4 <= 1 transfers at n = 0 (with beta_0 = 9/8 > 1); MNBE(Q_1) = 3/8 < 3/4 stops it;
  // Q_2 = Q_1/2 + (r + Q_1(s')/2)/2 = (91/48, 59/48), E_2 = 9/16, MNBE(Q_2) = 9/32: no transfer.
  const auto mnbe_safe = swap_run(TargetRule::mnbe_safe, a);
  CHECK(decisions(mnbe_safe) == std::vector<bool>{true, false, false});
  CHECK(mnbe_safe[2].error.upper == Approx(9.0 / 16).epsilon(1e-12));
  CHECK(count_transfers(mnbe_safe).beta_above_1 == 1);
  // oracle-safe: Delta = 3/2 > E_0 = 4/3, and Q-learning's E_1 = 2/3, E_2 = 5/12 (Q_1 = (1, 0),
  // Q_2 = (1, 1/4)) are smaller still: it never transfers, as Theorem 4 requires.
  const auto oracle = swap_run(TargetRule::oracle_safe, a);
  CHECK(decisions(oracle) == std::vector<bool>{false, false, false});
  CHECK(oracle[1].error.upper == Approx(2.0 / 3).epsilon(1e-12));
  CHECK(oracle[2].error.upper == Approx(5.0 / 12).epsilon(1e-12));
  CHECK(count_transfers(oracle).transfers == 0);
  // sampled-mnbe-safe: with deterministic moves the one-draw Bellman errors are the exact ones.
  CHECK(decisions(swap_run(TargetRule::sampled_mnbe_safe, a)) == decisions(mnbe_safe));
  // q-learning never transfers.
  CHECK(decisions(swap_run(TargetRule::q_learning, a)) == std::vector<bool>{false, false, false});

  // Source B = Q* + (1, 1) = (7/3, 5/3): Delta = 1 <= 4/3, so oracle-safe transfers at n = 0
  // (beta_0 = 3/4); Q_1 = (11/6, 7/6), E_1 = 1/2 < 1 stops it; Q_2 = (41/24, 25/24), E_2 = 3/8.
  const std::vector<double> b = doubles({Q("7/3"), Q("5/3")});
  const auto oracle_b = swap_run(TargetRule::oracle_safe, b);
  CHECK(decisions(oracle_b) == std::vector<bool>{true, false, false});
  CHECK(oracle_b[0].beta_upper <= 1);
  CHECK(oracle_b[1].error.upper == Approx(0.5).epsilon(1e-12));
  CHECK(oracle_b[2].error.upper == Approx(3.0 / 8).epsilon(1e-12));
  CHECK(count_transfers(oracle_b).beta_above_1 + count_transfers(oracle_b).beta_maybe_above_1 == 0);
  // mnbe-safe on B: MNBE(Q_B) = 1/2 <= 1, then MNBE(Q_1) = 1/4 and MNBE(Q_2) = 3/16 are below 1/2.
  CHECK(decisions(swap_run(TargetRule::mnbe_safe, b)) == std::vector<bool>{true, false, false});

  // The exact deciders agree with the hand values.
  const std::vector<Rational> qstar{Q("4/3"), Q("2/3")}, qa{Q("17/6"), Q("13/6")}, zero{0, 0};
  const SafeConditionResult o = oracle_safe_condition_exact(qstar, qa, zero);
  CHECK(o.mnbe_source == Q("3/2"));
  CHECK(o.mnbe_current == Q("4/3"));
  CHECK_FALSE(o.transfer);
  const SafeConditionResult m = safe_condition_exact(swap_mdp(), qa, zero);
  CHECK(m.mnbe_source == Q("3/4"));
  CHECK(m.mnbe_current == 1);
  CHECK(m.transfer);
  CHECK(sampled_safe_condition_exact(swap_mdp(), {1, 0}, qa, zero).mnbe_source == Q("3/4"));
  CHECK_THROWS_AS(sampled_safe_condition_exact(swap_mdp(), {1, 2}, qa, zero), std::invalid_argument);
  CHECK_THROWS_AS(oracle_safe_condition_exact(qstar, {0}, zero), std::invalid_argument);
}

TEST_CASE("on a stochastic run every rule's decisions match an exact replay of the same draws") {
  // The hand pair's target (docs/input-format.md): row (1,1) moves to 0 or 1 with 3/5, 2/5.
  const Mdp target = test::make_mdp(2, 2, Q("3/5"), {Q("9/10"), 0, 0, Q("1/2")},
                                    {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("3/5")}, {1, Q("2/5")}}});
  const std::vector<Rational> qstar{Q("9/4"), Q("393/380"), Q("393/380"), Q("131/76")};
  // A source Q_s = Q* + (1/2, -1/2, 1/4, 0): Delta = 1/2.
  const std::vector<Rational> qs{Q("11/4"), Q("203/380"), Q("488/380"), Q("131/76")};
  const SimModel sim = make_sim_model(target);
  const QStarBounds bounds = qstar_bounds(certify_qstar(target, SolveMode::exact));
  const std::vector<double> qs_d = doubles(qs);
  for (TargetRule rule : {TargetRule::no_safe, TargetRule::mnbe_safe, TargetRule::oracle_safe, TargetRule::sampled_mnbe_safe})
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
      RunConfig c;
      c.seed = seed;
      c.steps = 3;
      c.rule = rule;
      c.q0 = {0, 0, 0, 0};
      c.q_source = &qs_d;
      const auto rec = run_ttql(sim, bounds, c, mnbe(sim, qs_d));
      // The replay: the same draws, the same rule, in exact rationals (alpha = 1/n).
      Rng rng(seed);
      std::vector<Rational> q(4, 0);
      for (std::size_t n = 0; n < 3; ++n) {
        std::vector<std::uint32_t> draws(4);
        for (std::size_t sa = 0; sa < 4; ++sa) draws[sa] = sim.sample(sa, rng);
        SafeConditionResult d;
        if (rule == TargetRule::no_safe) d.transfer = true;
        else if (rule == TargetRule::mnbe_safe) d = safe_condition_exact(target, qs, q);
        else if (rule == TargetRule::oracle_safe) d = oracle_safe_condition_exact(qstar, qs, q);
        else d = sampled_safe_condition_exact(target, draws, qs, q);
        if (rule != TargetRule::no_safe) REQUIRE(abs(d.mnbe_source - d.mnbe_current) > Rational(1, 1000000));  // no near tie
        INFO(rule_name(rule) << ", seed " << seed << ", n = " << n);
        CHECK(rec[n].transferred == d.transfer);
        const std::vector<Rational>& tq = d.transfer ? qs : q;
        std::vector<Rational> next(4);
        const Rational alpha(1, n + 1);
        for (std::size_t sa = 0; sa < 4; ++sa) {
          const std::size_t s = draws[sa];
          const Rational v = std::max(tq[2 * s], tq[2 * s + 1]);
          next[sa] = (1 - alpha) * q[sa] + alpha * (target.reward[sa] + target.gamma * v);
        }
        q = next;
        Rational e = 0;
        for (std::size_t i = 0; i < 4; ++i) e = std::max<Rational>(e, abs(q[i] - qstar[i]));
        CHECK(rec[n + 1].error.lower <= e.convert_to<double>() + 1e-12);
        CHECK(rec[n + 1].error.upper >= e.convert_to<double>() - 1e-12);
      }
    }
}
