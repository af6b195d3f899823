#include "ttql/results/delta.hpp"

namespace ttql {

SupDistance sup_distance(const CubeMdp& a, const CubeMdp& b) {
  if (&a == &b) return {RatInterval::point(0), 0};  // the same MDP: exactly zero
  SupDistance d{RatInterval::point(0), 0};
  for (std::size_t i = 0; i < a.cert.size(); ++i) {
    RatInterval e = abs_difference(a.cert.enclosure(i), b.cert.enclosure(i));
    if (e.hi > d.value.hi) d.argmax = i;
    d.value = max_of(d.value, e);
  }
  return d;
}

Instance delta_instance(const CornerCube& cube, const SupDistance& delta) {
  const std::size_t actions = cube.distinct[cube.source].mdp.actions;
  Instance in;
  in.theorem = "delta";
  in.params = Json::object();
  in.statement = "Delta(M1,M2) = ||Q1* - Q2*||_inf lies in lhs (rhs repeats it)";
  in.lhs = delta.value;
  in.rhs = delta.value;
  in.verdict = Verdict::holds;
  in.details = Json{{"lhs_from", Json{{"source", cube.distinct[cube.source].file}, {"target", cube.distinct[cube.target].file}}},
                    {"same_mdp", cube.source == cube.target},
                    {"argmax", {delta.argmax / actions, delta.argmax % actions}},
                    {"exact", delta.value.is_point()}};
  in.file = "delta.json";
  return in;
}

}  // namespace ttql
