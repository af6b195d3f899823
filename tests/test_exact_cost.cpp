// `--mode auto` predicts exact mode's cost (exact_cost.hpp) and takes the enclosure where
// exact would blow up; `--mode exact` is refused before any work above its limit.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "test_support.hpp"
#include "ttql/mdp/random_mdp.hpp"
#include "ttql/solve/exact_cost.hpp"
#include "ttql/solve/qstar.hpp"

using namespace ttql;
using test::Q;

namespace {
// One state, one action, reward 0, gamma = 1/2^j: B = (j + 1) + 1 + 2, work = 2 B^1.5.
Mdp one_state(std::size_t j) { return test::make_mdp(1, 1, Rational(Integer(1), Integer(1) << j), {Q("0")}, {{{0, 1}}}); }
}  // namespace

TEST_CASE("auto mode's exact-cost prediction: exact at the limit, enclosure one bit above", "[exact-cost]") {
  std::size_t b_max = static_cast<std::size_t>(std::pow(kAutoExactMaxWork / 2, 2.0 / 3));
  while (2 * std::pow(static_cast<double>(b_max + 1), 1.5) <= kAutoExactMaxWork) ++b_max;
  while (2 * std::pow(static_cast<double>(b_max), 1.5) > kAutoExactMaxWork) --b_max;
  const Mdp at = one_state(b_max - 4), above = one_state(b_max - 3);
  CHECK(predict_exact_cost(at).entry_bits == b_max);
  CHECK(predict_exact_cost(above).entry_bits == b_max + 1);
  CHECK(auto_enclosure_reason(at, kAutoExactMaxStates).empty());
  CHECK_FALSE(auto_enclosure_reason(above, kAutoExactMaxStates).empty());
  const QStarCertificate c = certify_qstar(above, SolveMode::automatic);
  CHECK(c.method == "enclose");
  CHECK(c.method_reason.find("predicted work") != std::string::npos);
  CHECK(c.enclosure(0).contains(0));
}

TEST_CASE("a 200x4 pair at gamma = 1e-300 in auto mode takes the enclosure", "[exact-cost]") {
  RandomPairSpec spec;
  spec.states = 200, spec.actions = 4, spec.gamma = Rational(Integer(1), Integer("1" + std::string(300, '0')));
  spec.differ = "r";
  const MdpPair pair = random_pair(spec);
  const QStarCertificate c = certify_qstar(pair.target, SolveMode::automatic);
  CHECK(c.method == "enclose");
  CHECK_FALSE(c.method_reason.empty());
    const Rational slack = 2 * spec.gamma;  // Q* lies in [r, r + gamma / (1 - gamma)] (rewards in [0, 1])
  for (std::size_t i = 0; i < pair.target.pairs(); i += 97) {
    CHECK(c.enclosure(i).hi >= pair.target.reward[i]);
    CHECK(c.enclosure(i).lo <= pair.target.reward[i] + slack);
  }
  // The same MDP at gamma = 9/10 stays exact.
  spec.gamma = Q("9/10");
  CHECK(auto_enclosure_reason(random_pair(spec).target, kAutoExactMaxStates).empty());
}

TEST_CASE("explicit exact mode is refused before any work above its limit, naming it", "[exact-cost]") {
  // 100 absorbing states at gamma = 1/2^100000: work = 100^2 * 101 * B^1.5 with B > 10^5.
  std::vector<std::vector<std::pair<std::size_t, Rational>>> rows;
  for (std::size_t s = 0; s < 100; ++s) rows.push_back({{s, 1}});
  const Mdp huge = test::make_mdp(100, 1, Rational(Integer(1), Integer(1) << 100000), std::vector<Rational>(100, Q("1/3")), rows);
  CHECK(predict_exact_cost(huge).work > kExactMaxWork);
  try {
    certify_qstar(huge, SolveMode::exact);
    FAIL("not refused");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("above the limit") != std::string::npos);
  }
}

TEST_CASE("exact mode with many-digit data (fraction-free LU) solves T q = q exactly", "[exact-cost]") {
  // A reward of 3000 digits: about 20000 bits per integer of the system, above 1200 per state.
  std::string digits = "1";
  for (int i = 0; i < 3000; ++i) digits += static_cast<char>('0' + (i * 7 + 3) % 10);
  Rational reward(Integer(digits), Integer("1" + std::string(3000, '0')) * 3);
  canonicalize(reward);
  const Mdp m = test::make_mdp(2, 2, Q("9/10"), {reward, Q("0"), Q("0"), Q("1/2")},
                               {{{0, Q("1/2")}, {1, Q("1/2")}}, {{1, 1}}, {{1, 1}}, {{0, Q("3/10")}, {1, Q("7/10")}}});
  CHECK(predict_exact_cost(m).entry_bits > 2400 * 2);
  const QStarCertificate c = certify_qstar(m, SolveMode::exact);
  REQUIRE(c.exact_q);
  CHECK(test::naive_bellman(m, *c.exact_q) == *c.exact_q);
}
