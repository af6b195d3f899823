#include "ttql/results/prop1_instances.hpp"

#include "ttql/core/decide.hpp"

namespace ttql {

std::vector<Instance> prop1_instances(const MdpPair& pair, const PairDistances& distances, const RatInterval& delta) {
  std::vector<Instance> out;
  const Side sides[2] = {Side::source, Side::target};
  for (PNorm norm : {PNorm::induced, PNorm::entrywise})
    for (Side gp : sides)
      for (Side gpp : sides)
        for (Side rp : sides)
          for (Side rpp : sides) {
            const Prop1Bound b = prop1_rhs(pair, distances, gp, gpp, rp, rpp, norm);
            Instance in;
            in.theorem = "prop1";
            in.lhs = delta;
            in.rhs = RatInterval::point(b.total);
            in.verdict = decide_less_equal(in.lhs, in.rhs);
            in.of = Prop1Of{gp, gpp, rp, rpp, norm, distances.reward, distances.transition(norm), b};
            out.push_back(std::move(in));
          }
  return out;
}

}  // namespace ttql
