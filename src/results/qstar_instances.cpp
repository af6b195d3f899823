#include "ttql/results/qstar_instances.hpp"

#include "ttql/core/decide.hpp"

namespace ttql {

Instance qstar_instance(const CornerCube& cube, std::size_t j, const std::string& role,
                        const std::optional<ReferenceCheck>& reference) {
  const CubeMdp& s = cube.distinct[j];
  Instance in;
  in.theorem = "qstar";
  in.lhs = RatInterval{0, s.cert.residual_bound};
  in.rhs = RatInterval::point(s.cert.residual_bound);
  in.verdict = decide_less_equal(in.lhs, in.rhs);
  in.of = QStarOf{role,           s.corners, s.mdp.states, s.mdp.actions, s.mdp.gamma,
                  std::make_shared<const QStarCertificate>(s.cert), reference};
  return in;
}

}  // namespace ttql
