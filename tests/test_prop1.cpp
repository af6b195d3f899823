// Proposition 1 terms against hand computation (docs/input-format.md's worked pair).
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "ttql/results/corner_cube.hpp"
#include "ttql/results/prop1.hpp"

using namespace ttql;
using test::Q;

namespace {
MdpPair hand_pair() {
  MdpPair p;
  p.name = "hand";
  p.source = test::make_mdp(2, 2, Q("1/2"), {1, 0, 0, Q("1/2")},
                            {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("1/2")}, {1, Q("1/2")}}});
  p.target = test::make_mdp(2, 2, Q("3/5"), {Q("9/10"), 0, 0, Q("1/2")},
                            {{{0, 1}}, {{1, 1}}, {{1, 1}}, {{0, Q("3/5")}, {1, Q("2/5")}}});
  return p;
}
}  // namespace

TEST_CASE("component distances by hand") {
  MdpPair p = hand_pair();
  PairDistances d = measure_distances(p);
  CHECK(d.reward == Q("1/10"));
  CHECK(d.transition_induced == Q("1/5"));    // |1/2-3/5| + |1/2-2/5|
  CHECK(d.transition_entrywise == Q("1/10"));
  // rows with disjoint supports: induced distance 2
  Mdp a = test::make_mdp(2, 1, 0, {0, 0}, {{{0, 1}}, {{1, 1}}});
  Mdp b = test::make_mdp(2, 1, 0, {0, 0}, {{{1, 1}}, {{1, 1}}});
  CHECK(transition_distance(a, b, PNorm::induced) == 2);
  CHECK(transition_distance(a, b, PNorm::entrywise) == 1);
  // reward norms: the largest |r|, whether it is the largest or the smallest reward
  CHECK(d.source_reward_norm == 1);
  CHECK(d.target_reward_norm == Q("9/10"));
  CHECK(reward_sup_norm(test::make_mdp(3, 1, 0, {Q("1/2"), Q("-3/4"), 0}, {{{0, 1}}, {{0, 1}}, {{0, 1}}})) == Q("3/4"));
  CHECK(reward_sup_norm(test::make_mdp(2, 1, 0, {Q("-1/5"), Q("-1/5")}, {{{0, 1}}, {{0, 1}}})) == Q("1/5"));
  CHECK(reward_sup_norm(test::make_mdp(2, 1, 0, {2, -1}, {{{0, 1}}, {{0, 1}}})) == 2);
}

TEST_CASE("Proposition 1's right-hand side by hand") {
  MdpPair p = hand_pair();
  PairDistances d = measure_distances(p);
  // gamma' = gamma'' = 1/2, r' = r'' = r1 (norm 1):
  // 0.1/0.5 + 0.5*1/0.25*0.2 + 0.1/(0.5*0.4)*1 = 0.2 + 0.4 + 0.5
  Prop1Bound b = prop1_rhs(p, d, Side::source, Side::source, Side::source, Side::source, PNorm::induced);
  CHECK(b.reward_term == Q("1/5"));
  CHECK(b.transition_term == Q("2/5"));
  CHECK(b.gamma_term == Q("1/2"));
  CHECK(b.total == Q("11/10"));
  // gamma'' = 3/5, r' = r2 (norm 9/10), entrywise: 0.6*0.9/0.16*0.1 = 27/80
  Prop1Bound e = prop1_rhs(p, d, Side::source, Side::target, Side::target, Side::target, PNorm::entrywise);
  CHECK(e.transition_term == Q("27/80"));
  CHECK(e.gamma_term == Q("9/20"));
}

TEST_CASE("auxiliary corners take each component from the named side") {
  MdpPair p = hand_pair();
  Mdp m = make_corner(p, Corner{Side::target, Side::source, Side::source});
  CHECK(m.gamma == Q("1/2"));
  CHECK(m.reward == p.source.reward);
  CHECK(m.rows[3][0].probability == Q("3/5"));
  CHECK(Corner{Side::target, Side::source, Side::target}.label() == "P2,r1,g2");
}

TEST_CASE("corner MDPs share the pair's rows, and a change to one reaches no other") {
  MdpPair p = hand_pair();
  CornerCube cube = build_corner_cube(p);
  REQUIRE(cube.distinct.size() == 8);  // P, r and gamma all differ
  for (std::size_t k = 0; k < 8; ++k) {
    const Mdp& side = kCorners[k].p == Side::source ? p.source : p.target;
    const Mdp& rewards = kCorners[k].r == Side::source ? p.source : p.target;
    CHECK(cube.distinct[cube.of_corner[k]].mdp.rows.shares_with(side.rows));
    CHECK(cube.distinct[cube.of_corner[k]].mdp.reward.shares_with(rewards.reward));
  }
  Mdp copy = p.source;
  REQUIRE(copy.rows.shares_with(p.source.rows));
  copy.rows.edit()[3][0].probability = Q("1/4");
  copy.rows.edit()[3][1].probability = Q("3/4");
  CHECK_FALSE(copy.rows.shares_with(p.source.rows));
  CHECK(p.source.rows[3][0].probability == Q("1/2"));
  CHECK(cube.distinct[cube.source].mdp.rows[3][0].probability == Q("1/2"));
  CHECK_FALSE(copy == p.source);
}

TEST_CASE("a moved-from Mdp is empty and usable, and its new owner holds the data") {
  MdpPair p = hand_pair();
  Mdp moved = std::move(p.source);
  CHECK(p.source.rows.empty());
  CHECK(p.source.reward.size() == 0);
  p.source.reward.push_back(Q("1/3"));
  CHECK(p.source.reward[0] == Q("1/3"));
  CHECK(moved.rows.size() == 4);
  CHECK(moved.rows[3][1].probability == Q("1/2"));
  Mdp assigned;
  assigned = std::move(moved);
  CHECK(moved.rows.empty());
  CHECK(assigned.reward[3] == Q("1/2"));
}

TEST_CASE("a pair whose P or r is the same holds it once") {
  MdpPair p = hand_pair();
  p.target.rows = TransitionRows(std::vector<std::vector<Transition>>(p.source.rows.begin(), p.source.rows.end()));
  REQUIRE_FALSE(p.target.rows.shares_with(p.source.rows));
  share_equal_components(p);
  CHECK(p.target.rows.shares_with(p.source.rows));
  CHECK_FALSE(p.target.reward.shares_with(p.source.reward));  // r(0, 0) differs
  MdpPair q = hand_pair();
  q.target.reward = std::vector<Rational>(q.source.reward.begin(), q.source.reward.end());
  share_equal_components(q);  // rows (3, *) differ
  CHECK_FALSE(q.target.rows.shares_with(q.source.rows));
  CHECK(q.target.rows[3][0].probability == Q("3/5"));
  CHECK(q.target.reward.shares_with(q.source.reward));
}

TEST_CASE("step bounds and chains by hand") {
  MdpPair p = hand_pair();
  PairDistances d = measure_distances(p);
  const Corner start{Side::source, Side::source, Side::source};
  CHECK(step_bound(p, d, start, Component::r, PNorm::induced) == Q("1/5"));
  CHECK(step_bound(p, d, start, Component::P, PNorm::induced) == Q("2/5"));
  CHECK(step_bound(p, d, start, Component::gamma, PNorm::induced) == Q("1/2"));
  // the proof's own order r, P, gamma: r at g1, P at (r2, g1), gamma at r2
  const Corner after_r = flip(start, Component::r);
  CHECK(step_bound(p, d, after_r, Component::P, PNorm::induced) == Q("9/25"));  // 0.5*0.9/0.25*0.2
  CHECK(all_orders().size() == 6);
  CHECK(order_name(all_orders()[0]) == "r,P,gamma");
}
