#include "ttql/documents/pair_certificates.hpp"


namespace ttql {
namespace {

const char* index_of(Side s) { return s == Side::source ? "1" : "2"; }

Json table_index_json(const TableIndex& i) { return Json{i.state, i.action}; }

// The header members every pair document shares, from the instance.
Certificate decided(const Instance& instance) {
  Certificate c;
  c.theorem = instance.theorem;
  c.lhs = instance.lhs;
  c.rhs = instance.rhs;
  c.verdict = instance.verdict;
  return c;
}

Certificate delta_certificate(const Instance& instance, const DeltaOf& of) {
  Certificate c = decided(instance);
  c.params = Json::object();
  c.statement = "Delta(M1,M2) = ||Q1* - Q2*||_inf lies in lhs (rhs repeats it)";
  // The source's certificate, and the target's (the same file when they are one MDP).
  const std::string target_file = of.same_mdp ? "qstar-source.json" : "qstar-target.json";
  c.details = Json{{"lhs_from", Json{{"source", "qstar-source.json"}, {"target", target_file}}},
                   {"same_mdp", of.same_mdp},
                   {"argmax", table_index_json(of.argmax)},
                   {"exact", instance.lhs.is_point()}};
  c.file = "delta.json";
  return c;
}

Certificate prop1_certificate(const Instance& instance, const Prop1Of& of) {
  Certificate c = decided(instance);
  const char* norm = pnorm_name(of.norm);
  c.params = Json{{"gamma_p", side_name(of.gamma_p)}, {"gamma_pp", side_name(of.gamma_pp)}, {"r_p", side_name(of.r_p)},
                  {"r_pp", side_name(of.r_pp)},       {"norm", norm}};
  c.statement = std::string("Delta(M1,M2) <= ||r1-r2||/(1-gamma_") + index_of(of.gamma_p) + ") + gamma_" +
                index_of(of.gamma_pp) + " ||r_" + index_of(of.r_p) + "|| / (1-gamma_" + index_of(of.gamma_pp) +
                ")^2 ||P1-P2||_" + norm + " + |gamma1-gamma2| / ((1-gamma1)(1-gamma2)) ||r_" + index_of(of.r_pp) + "||";
  c.details = Json{{"terms", Json{{"reward_distance", rational_json(of.reward_distance)},
                                  {"transition_distance", rational_json(of.transition_distance)},
                                  {"reward_term", rational_json(of.bound.reward_term)},
                                  {"transition_term", rational_json(of.bound.transition_term)},
                                  {"gamma_term", rational_json(of.bound.gamma_term)}}},
                   {"lhs_from", "delta.json"}};
  c.file = std::string("prop1-g") + index_of(of.gamma_p) + "-g" + index_of(of.gamma_pp) + "-r" + index_of(of.r_p) + "-r" +
           index_of(of.r_pp) + "-" + norm + ".json";
  return c;
}

Certificate chain_certificate(const Instance& instance, const ChainOf& of) {
  Certificate c = decided(instance);
  const std::string order = order_name(of.order), norm = pnorm_name(of.norm);
  Json steps = Json::array();
  for (const ChainStep& s : of.steps)
    steps.push_back(Json{{"component", component_name(s.component)}, {"from", s.from.label()}, {"to", s.to.label()},
                         {"bound", rational_json(s.bound)}});
  c.params = Json{{"order", order}, {"norm", norm}};
  c.statement = "Delta(M1,M2) <= sum of the three one-component bounds along the order " + order + " (||P1-P2|| read as " +
                norm + ")";
  c.details = Json{{"steps", steps}, {"lhs_from", "delta.json"}};
  c.file = "prop1.chain-" + file_token(order) + "-" + norm + ".json";
  return c;
}

Certificate step_certificate(const Instance& instance, const StepOf& of) {
  Certificate c = decided(instance);
  const char* component = component_name(of.component);
  c.params = Json{{"component", component}, {"from", of.from.label()}, {"to", of.to.label()}};
  if (of.norm) c.params["norm"] = pnorm_name(*of.norm);
  c.statement = std::string("||Q*(") + of.from.label() + ") - Q*(" + of.to.label() + ")||_inf <= the " + component +
                "-step bound cited from Csaji (2008)";
  Json orders = Json::array();
  for (const auto& order : of.orders) orders.push_back(order_name(order));
  c.details = Json{{"lhs_from", Json{{"from", qstar_file(of.from_mdp)}, {"to", qstar_file(of.to_mdp)}}},
                   {"same_mdp", of.same_mdp},
                   {"argmax", table_index_json(of.argmax)},
                   {"orders", orders}};
  c.file = std::string("prop1.step-") + component + "-" + file_token(of.from.label()) +
           (of.norm ? std::string("-") + pnorm_name(*of.norm) : std::string()) + ".json";
  return c;
}

}  // namespace

std::string file_token(const std::string& label) {
  std::string out = label;
  for (char& c : out)
    if (c == ',') c = '-';
  return out;
}

std::string qstar_file(const CubeMdpRef& mdp) {
  return mdp.source ? "qstar-source.json" : mdp.target ? "qstar-target.json" : "qstar-" + file_token(mdp.first.label()) + ".json";
}

Certificate pair_certificate(const Instance& instance) {
  return std::visit(
      [&](const auto& of) -> Certificate {
        using Of = std::decay_t<decltype(of)>;
        if constexpr (std::is_same_v<Of, QStarOf>) return qstar_certificate(instance, of);
        else if constexpr (std::is_same_v<Of, DeltaOf>) return delta_certificate(instance, of);
        else if constexpr (std::is_same_v<Of, Prop1Of>) return prop1_certificate(instance, of);
        else if constexpr (std::is_same_v<Of, ChainOf>) return chain_certificate(instance, of);
        else return step_certificate(instance, of);
      },
      instance.of);
}

}  // namespace ttql
