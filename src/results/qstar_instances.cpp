#include "ttql/results/qstar_instances.hpp"

#include <memory>

namespace ttql {
namespace {

Json q_grid(std::size_t states, std::size_t actions, const QStarCertificate& c) {
  Json grid = Json::array();
  for (std::size_t s = 0; s < states; ++s) {
    Json row = Json::array();
    for (std::size_t a = 0; a < actions; ++a) row.push_back(interval_json(c.enclosure(s * actions + a)));
    grid.push_back(row);
  }
  return grid;
}

Json corner_json(Corner c) {
  return Json{{"P", side_name(c.p)}, {"r", side_name(c.r)}, {"gamma", side_name(c.gamma)}};
}

}  // namespace

Instance qstar_instance(const CornerCube& cube, std::size_t j, const std::string& role, const Json& reference) {
  const CubeMdp& s = cube.distinct[j];
  Instance in;
  in.theorem = "qstar";
  in.params = Json{{"mdp", role}, {"corner", s.corners[0].label()}};
  in.statement = "||T q_hat - q_hat||_inf <= residual_bound for the Bellman optimality operator T of this MDP, "
                 "hence |Q*(s,a) - q_hat(s,a)| <= residual_bound / (1 - gamma) for every (s,a)";
  in.lhs = RatInterval{0, s.cert.residual_bound};
  in.rhs = RatInterval::point(s.cert.residual_bound);
  in.verdict = decide_less_equal(in.lhs, in.rhs);
  Json corners = Json::array();
  for (Corner c : s.corners) corners.push_back(c.label());
  Json witness{{"kind", s.cert.exact_witness() ? "exact" : "residual"}};
  if (!s.cert.exact_witness()) {
    witness["residual_bound"] = rational_json(s.cert.residual_bound);
    witness["radius"] = rational_json(s.cert.radius);
  }
  in.details = Json{{"mdp", corner_json(s.corners[0])},
                    {"same_mdp_as", corners},
                    {"states", s.mdp.states},
                    {"actions", s.mdp.actions},
                    {"gamma", rational_json(s.mdp.gamma)},
                    {"method", s.cert.method},
                    {"policy", s.cert.policy},
                    {"q", nullptr},  // large_details
                    {"witness", witness}};
  if (!reference.is_null()) in.details["reference"] = reference;
  // The grid is built only while its document is: shared, so the instance may outlive the cube.
  auto cert = std::make_shared<const QStarCertificate>(s.cert);
  in.large_details = [cert, states = s.mdp.states, actions = s.mdp.actions](Json& j) {
    j["q"] = q_grid(states, actions, *cert);
  };
  in.file = role == "source" ? "qstar-source.json" : role == "target" ? "qstar-target.json" : s.file;
  return in;
}

}  // namespace ttql
