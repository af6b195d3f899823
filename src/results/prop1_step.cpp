#include "ttql/results/prop1_step.hpp"

#include "ttql/results/delta.hpp"
#include "ttql/core/decide.hpp"

namespace ttql {
namespace {

// The orders of the proof's chain that take this step (change `c` while at `from`).
std::vector<std::array<Component, 3>> orders_through(Corner from, Component c) {
  std::vector<std::array<Component, 3>> orders;
  for (const auto& order : all_orders()) {
    Corner at = kSourceCorner;
    for (Component k : order) {
      if (k == c && at == from) orders.push_back(order);
      at = flip(at, k);
    }
  }
  return orders;
}

bool at_source(Corner from, Component c) {
  return (c == Component::r && from.r == Side::source) || (c == Component::P && from.p == Side::source) ||
         (c == Component::gamma && from.gamma == Side::source);
}

}  // namespace

std::vector<Instance> prop1_step_instances(const MdpPair& pair, const PairDistances& distances, const CornerCube& cube) {
  std::vector<Instance> out;
  for (Component c : {Component::r, Component::P, Component::gamma})
    for (Corner from : kCorners) {
      if (!at_source(from, c)) continue;
      const Corner to = flip(from, c);
      const std::size_t a = cube.index_of(from), b = cube.index_of(to);
      const SupDistance dist = sup_distance(cube.distinct[a], cube.distinct[b]);
      const std::vector<PNorm> norms =
          c == Component::P ? std::vector<PNorm>{PNorm::induced, PNorm::entrywise} : std::vector<PNorm>{PNorm::induced};
      for (PNorm norm : norms) {
        Instance in;
        in.theorem = "prop1.step";
        in.lhs = dist.value;
        in.rhs = RatInterval::point(step_bound(pair, distances, from, c, norm));
        in.verdict = decide_less_equal(in.lhs, in.rhs);
        const std::size_t actions = pair.source.actions;
        in.of = StepOf{c,
                       from,
                       to,
                       c == Component::P ? std::optional<PNorm>(norm) : std::nullopt,
                       cube.ref(a),
                       cube.ref(b),
                       a == b,
                       TableIndex{dist.argmax / actions, dist.argmax % actions},
                       orders_through(from, c)};
        out.push_back(std::move(in));
      }
    }
  return out;
}

}  // namespace ttql
