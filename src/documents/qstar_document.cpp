#include <memory>

#include "ttql/documents/enclosure_text.hpp"
#include "ttql/documents/pair_certificates.hpp"

namespace ttql {
namespace {

// The grid [[{"lo": .., "hi": ..} per action] per state] exactly as dump_document prints a
// top-level member's value (1-space indent), written straight to text: as an nlohmann value a
// 10^6 x 4 grid is about 1 GB (tests/test_certificates.cpp compares it with the library's own).
void write_q_grid(std::string& out, std::size_t states, std::size_t actions, const QStarCertificate& c) {
  const bool dyadic = c.q_hat_rational.empty();
  EnclosureText text(c.radius);
  auto endpoint = [&](std::size_t i, bool upper) {  // digits, '-' and '/': nothing to escape
    if (dyadic) return text.append(out, c.q_hat_dyadic[i], c.q_hat_scale, upper);
    const RatInterval e = c.enclosure(i);
    out += to_rational_string(upper ? e.hi : e.lo);
  };
  out += "[\n";
  for (std::size_t s = 0; s < states; ++s) {
    out += "  [\n";
    for (std::size_t a = 0; a < actions; ++a) {
      out += "   {\n    \"lo\": \"";
      endpoint(s * actions + a, false);
      out += "\",\n    \"hi\": \"";
      endpoint(s * actions + a, true);
      out += a + 1 < actions ? "\"\n   },\n" : "\"\n   }\n";
    }
    out += s + 1 < states ? "  ],\n" : "  ]\n";
  }
  out += " ]";
}

Json corner_json(Corner c) {
  return Json{{"P", side_name(c.p)}, {"r", side_name(c.r)}, {"gamma", side_name(c.gamma)}};
}

Json reference_json(const ReferenceCheck& r) {
  return Json{{"method", r.method},
              {"precision_bits", r.precision_bits},
              {"iterations", r.iterations},
              {"radius", rational_json(r.radius)},
              {"width_reached", r.width_reached},
              {"agrees", true}};
}

}  // namespace

Certificate qstar_certificate(const Instance& instance, const QStarOf& of) {
  const QStarCertificate& cert = *of.cert;
  Certificate in;
  in.theorem = instance.theorem;
  in.params = Json{{"mdp", of.role}, {"corner", of.corners[0].label()}};
  in.statement = "||T q_hat - q_hat||_inf <= residual_bound for the Bellman optimality operator T of this MDP, "
                 "hence |Q*(s,a) - q_hat(s,a)| <= residual_bound / (1 - gamma) for every (s,a)";
  in.lhs = instance.lhs;
  in.rhs = instance.rhs;
  in.verdict = instance.verdict;
  Json corners = Json::array();
  for (Corner c : of.corners) corners.push_back(c.label());
  Json witness{{"kind", cert.exact_witness() ? "exact" : "residual"}};
  if (!cert.exact_witness()) {
    witness["residual_bound"] = rational_json(cert.residual_bound);
    witness["radius"] = rational_json(cert.radius);
  }
  in.details = Json{{"mdp", corner_json(of.corners[0])},
                    {"same_mdp_as", corners},
                    {"states", of.states},
                    {"actions", of.actions},
                    {"gamma", rational_json(of.gamma)},
                    {"method", cert.method},
                    {"policy", cert.policy},
                    {"q", nullptr},  // large_text
                    {"witness", witness}};
  if (of.reference) in.details["reference"] = reference_json(*of.reference);
  in.large_key = "q";
  in.large_text = [shared = of.cert, states = of.states, actions = of.actions](std::string& out) {
    write_q_grid(out, states, actions, *shared);
  };
  in.file = qstar_file(CubeMdpRef{of.role == "source", of.role == "target", of.corners[0]});
  return in;
}

}  // namespace ttql
