// The reference's exact residual range (ExactResidualRows) against the naive exact Bellman
// operator of the tests, on every arithmetic path: 128-bit dot products, 64-bit rows with wide
// numerators, GMP rows beyond 64 bits, and iterates beyond 62 bits over their power of two.
#include <catch2/catch.hpp>
#include <random>
#include <stdexcept>

#include "test_support.hpp"
#include "ttql/solve/reference_residual.hpp"

using namespace ttql;
using test::Q;

namespace {

// The range of T q - q by the naive operator.
ResidualRange naive_range(const Mdp& m, const std::vector<Rational>& q) {
  const std::vector<Rational> tq = test::naive_bellman(m, q);
  ResidualRange r{tq[0] - q[0], tq[0] - q[0]};
  for (std::size_t i = 1; i < q.size(); ++i) {
    r.lowest = std::min(r.lowest, Rational(tq[i] - q[i]));
    r.highest = std::max(r.highest, Rational(tq[i] - q[i]));
  }
  return r;
}

// A random dyadic iterate: doubles of either sign, some of them scaled by 2^scale.
std::vector<Rational> random_dyadic(std::mt19937_64& rng, std::size_t n, int scale) {
  std::uniform_real_distribution<double> uni(-40, 40);
  std::vector<Rational> q;
  for (std::size_t i = 0; i < n; ++i) {
    Rational x(uni(rng));
    if (rng() % 3 == 0 && scale > 0) mpq_mul_2exp(x.backend().data(), x.backend().data(), static_cast<mp_bitcnt_t>(scale));
    if (rng() % 3 == 0 && scale < 0) mpq_div_2exp(x.backend().data(), x.backend().data(), static_cast<mp_bitcnt_t>(-scale));
    q.push_back(rng() % 7 == 0 ? Rational(0) : x);
  }
  return q;
}

// m with rows first and last replaced by (1 - p, p), p = 1 / den: rows over those denominators.
Mdp with_wide_rows(const Mdp& m, const Integer& first, const Integer& last) {
  std::vector<std::vector<std::pair<std::size_t, Rational>>> rows;
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    rows.emplace_back();
    for (const auto& t : m.rows[i]) rows.back().emplace_back(t.next, t.probability.value());
  }
  for (auto [i, den] : {std::pair{std::size_t{0}, &first}, std::pair{m.pairs() - 1, &last}}) {
    const Rational p(Integer(1), *den);
    rows[i] = {{0, 1 - p}, {m.states - 1, p}};
  }
  return test::make_mdp(m.states, m.actions, m.gamma, {m.reward.begin(), m.reward.end()}, rows);
}

void check_range(const Mdp& m, const std::vector<Rational>& q) {
  const ResidualRange got = ExactResidualRows(m).residual_range(q), want = naive_range(m, q);
  CHECK(got.lowest == want.lowest);
  CHECK(got.highest == want.highest);
}

}  // namespace

TEST_CASE("the exact residual range equals the naive operator's on random MDPs and iterates") {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    const Mdp m = test::random_mdp(rng, 1 + rng() % 6, 1 + rng() % 3, true);
    INFO("trial " << trial);
    check_range(m, random_dyadic(rng, m.pairs(), 0));      // small rows, 62-bit iterates: the 128-bit path
    check_range(m, random_dyadic(rng, m.pairs(), 80));     // iterates beyond 62 bits over their power of two
    check_range(m, random_dyadic(rng, m.pairs(), -1100));  // and below double range: 2^-1100
    // rows with numerators beyond 32 bits, and beyond 64 bits
    const Mdp wide = with_wide_rows(m, Integer(1) << 40, (Integer(1) << 70) + 1);
    check_range(wide, random_dyadic(rng, m.pairs(), 0));
    check_range(wide, random_dyadic(rng, m.pairs(), 90));
  }
}

TEST_CASE("the exact residual range of a hand-solved step") {
  // one state, r = 1, gamma = 1/2: T q - q = 1 - q / 2, so q = 1 gives the range [1/2, 1/2]
  const Mdp one = test::make_mdp(1, 1, Q("1/2"), {1}, {{{0, 1}}});
  const ResidualRange r = ExactResidualRows(one).residual_range({Rational(1)});
  CHECK(r.lowest == Q("1/2"));
  CHECK(r.highest == Q("1/2"));
  // two states, self-loops, r = (3, -1/3), gamma = 9/10, q = (1/4, 0): T q - q = (3 - 1/40, -1/3)
  const Mdp two = test::make_mdp(2, 1, Q("9/10"), {3, Q("-1/3")}, {{{0, 1}}, {{1, 1}}});
  const ResidualRange t = ExactResidualRows(two).residual_range({Q("1/4"), Rational(0)});
  CHECK(t.lowest == Q("-1/3"));
  CHECK(t.highest == Q("119/40"));
}

TEST_CASE("the exact residual range refuses what it cannot read exactly") {
  const Mdp m = test::make_mdp(1, 1, Q("1/2"), {1}, {{{0, 1}}});
  const ExactResidualRows rows(m);
  CHECK_THROWS_AS(rows.residual_range({Q("1/3")}), std::logic_error);  // not dyadic
  CHECK_THROWS_AS(rows.residual_range({}), std::logic_error);          // wrong size
}
