#include "ttql/results/prop1_chain.hpp"

#include "ttql/results/corner_cube.hpp"
#include "ttql/core/decide.hpp"

namespace ttql {

std::vector<Instance> prop1_chain_instances(const MdpPair& pair, const PairDistances& distances, const RatInterval& delta) {
  std::vector<Instance> out;
  for (PNorm norm : {PNorm::induced, PNorm::entrywise})
    for (const auto& order : all_orders()) {
      Corner at = kSourceCorner;
      Rational total = 0;
      ChainOf chain{order, norm, {}};
      for (Component c : order) {
        const Corner next = flip(at, c);
        const Rational bound = step_bound(pair, distances, at, c, norm);
        total += bound;
        chain.steps.push_back(ChainStep{c, at, next, bound});
        at = next;
      }
      Instance in;
      in.theorem = "prop1.chain";
      in.lhs = delta;
      in.rhs = RatInterval::point(total);
      in.verdict = decide_less_equal(in.lhs, in.rhs);
      in.of = std::move(chain);
      out.push_back(std::move(in));
    }
  return out;
}

}  // namespace ttql
