// delta, prop1, prop1.chain and prop1.step: everything recomputed in exact rationals.
#include <algorithm>

#include "checker.hpp"

namespace chk {
namespace {

mpq_class sup_norm(const std::vector<mpq_class>& r) {
  mpq_class m = 0;
  for (const auto& x : r) m = std::max(m, abs_of(x));
  return m;
}

struct Distances {
  const mpq_class &reward, &induced, &entrywise;
};
Distances distances(const PairFile& p) { return {p.reward_distance, p.induced_distance, p.entrywise_distance}; }

const Mdp& side(const PairFile& p, int k) { return k ? p.target : p.source; }

int side_of(const Node& n, const std::string& ptr) {
  const std::string& v = str(n, ptr);
  if (v != "source" && v != "target") reject(ptr, "expected source or target");
  return v == "target";
}

const mpq_class& norm_of(const Distances& d, const Node& n, const std::string& ptr) {
  const std::string& v = str(n, ptr);
  if (v != "induced" && v != "entrywise") reject(ptr, "expected induced or entrywise");
  return v == "induced" ? d.induced : d.entrywise;
}

Corner parse_corner(const Node& n, const std::string& ptr) {
  for (Corner c : all_corners())
    if (label(c) == str(n, ptr)) return c;
  reject(ptr, "not a corner label");
}

// The bound the proof cites for changing `component` at corner `from`.
mpq_class step_bound(const PairFile& p, const Distances& d, Corner from, const std::string& component,
                     const mpq_class& pnorm) {
  const mpq_class g = side(p, from.g).gamma;
  const mpq_class r = sup_norm(side(p, from.r).r);
  if (component == "r") return d.reward / (1 - g);
  if (component == "P") return g * r / ((1 - g) * (1 - g)) * pnorm;
  const mpq_class &g1 = p.source.gamma, &g2 = p.target.gamma;
  return abs_of(g1 - g2) / ((1 - g1) * (1 - g2)) * r;
}

Corner flipped(Corner c, const std::string& component) {
  (component == "r" ? c.r : component == "P" ? c.p : c.g) = 1;
  return c;
}

void expect_rational(const Node& n, const std::string& ptr, const mpq_class& expected) {
  if (rational(n, ptr) != expected) reject(ptr, "recomputed value is " + show(expected));
}

void expect_point_rhs(const Node& doc, const mpq_class& value) {
  if (!(interval(at(doc, "", "rhs"), "/rhs") == Interval{value, value})) reject("/rhs", "recomputed rhs is " + show(value));
}

void expect_lhs_is_delta(const Node& doc, Context& ctx, const Interval& lhs) {
  if (str(at(doc, "", "lhs_from"), "/lhs_from") != "delta.json") reject("/lhs_from", "expected delta.json");
  if (!(ctx.delta("/lhs_from") == lhs)) reject("/lhs", "differs from delta.json's lhs");
}

// lhs of a distance certificate from two Q* certificates; checks same_mdp and argmax too.
void check_distance(const Node& doc, const QStar& a, const QStar& b, bool same, const Mdp& shape, const Interval& lhs) {
  if (boolean(at(doc, "", "same_mdp"), "/same_mdp") != same) reject("/same_mdp", "wrong");
  auto [d, arg] = same ? std::pair<Interval, std::size_t>{Interval{0, 0}, 0} : sup_distance(a, b);
  if (!(lhs == d)) reject("/lhs", "recomputed enclosure is [" + show(d.lo) + ", " + show(d.hi) + "]");
  const auto& am = array(at(doc, "", "argmax"), "/argmax", 2);
  const std::size_t A = shape.A;
  if (index(am[0], "/argmax/0", shape.S) != arg / A || index(am[1], "/argmax/1", A) != arg % A)
    reject("/argmax", "expected [" + std::to_string(arg / A) + ", " + std::to_string(arg % A) + "]");
}

}  // namespace

std::pair<Interval, std::size_t> sup_distance(const QStar& a, const QStar& b) {
  Interval d{0, 0};
  std::size_t arg = 0;
  for (std::size_t i = 0; i < a.q.size(); ++i) {
    const Interval &x = a.q[i], &y = b.q[i];
    const mpq_class lo = std::max({mpq_class(0), mpq_class(x.lo - y.hi), mpq_class(y.lo - x.hi)});
    const mpq_class hi = std::max(mpq_class(x.hi - y.lo), mpq_class(y.hi - x.lo));
    d.lo = std::max(d.lo, lo);
    if (hi > d.hi) d.hi = hi, arg = i;
  }
  return {d, arg};
}

void verify_delta(const Node& doc, Context& ctx) {
  expect_keys(at(doc, "", "params"), "/params", {});
  const Node& from = at(doc, "", "lhs_from");
  expect_keys(from, "/lhs_from", {"source", "target"});
  const QStar& a = ctx.qstar(str(at(from, "/lhs_from", "source"), "/lhs_from/source"), "/lhs_from/source");
  const QStar& b = ctx.qstar(str(at(from, "/lhs_from", "target"), "/lhs_from/target"), "/lhs_from/target");
  if (!(a.same[0] == Corner{0, 0, 0}) || std::count(b.same.begin(), b.same.end(), Corner{1, 1, 1}) == 0)
    reject("/lhs_from", "must name the source's and the target's Q* certificates");
  const Interval lhs = interval(at(doc, "", "lhs"), "/lhs");
  check_distance(doc, a, b, same_mdp(ctx.pair, {0, 0, 0}, {1, 1, 1}), ctx.pair.source, lhs);
  if (boolean(at(doc, "", "exact"), "/exact") != (lhs.lo == lhs.hi)) reject("/exact", "wrong");
}

void verify_prop1(const Node& doc, Context& ctx) {
  const Node& p = at(doc, "", "params");
  expect_keys(p, "/params", {"gamma_p", "gamma_pp", "r_p", "r_pp", "norm"});
  const PairFile& pair = ctx.pair;
  const Distances d = distances(pair);
  const mpq_class gp = side(pair, side_of(at(p, "/params", "gamma_p"), "/params/gamma_p")).gamma;
  const mpq_class gpp = side(pair, side_of(at(p, "/params", "gamma_pp"), "/params/gamma_pp")).gamma;
  const mpq_class rp = sup_norm(side(pair, side_of(at(p, "/params", "r_p"), "/params/r_p")).r);
  const mpq_class rpp = sup_norm(side(pair, side_of(at(p, "/params", "r_pp"), "/params/r_pp")).r);
  const mpq_class& pn = norm_of(d, at(p, "/params", "norm"), "/params/norm");
  const mpq_class &g1 = pair.source.gamma, &g2 = pair.target.gamma;
  const mpq_class t_r = d.reward / (1 - gp), t_p = gpp * rp / ((1 - gpp) * (1 - gpp)) * pn,
                  t_g = abs_of(g1 - g2) / ((1 - g1) * (1 - g2)) * rpp;
  const Node& terms = at(doc, "", "terms");
  expect_keys(terms, "/terms", {"reward_distance", "transition_distance", "reward_term", "transition_term", "gamma_term"});
  expect_rational(at(terms, "/terms", "reward_distance"), "/terms/reward_distance", d.reward);
  expect_rational(at(terms, "/terms", "transition_distance"), "/terms/transition_distance", pn);
  expect_rational(at(terms, "/terms", "reward_term"), "/terms/reward_term", t_r);
  expect_rational(at(terms, "/terms", "transition_term"), "/terms/transition_term", t_p);
  expect_rational(at(terms, "/terms", "gamma_term"), "/terms/gamma_term", t_g);
  expect_point_rhs(doc, t_r + t_p + t_g);
  expect_lhs_is_delta(doc, ctx, interval(at(doc, "", "lhs"), "/lhs"));
}

void verify_chain(const Node& doc, Context& ctx) {
  const Node& p = at(doc, "", "params");
  expect_keys(p, "/params", {"order", "norm"});
  const Distances d = distances(ctx.pair);
  const mpq_class& pn = norm_of(d, at(p, "/params", "norm"), "/params/norm");
  const std::string& order = str(at(p, "/params", "order"), "/params/order");
  static const char* orders[] = {"r,P,gamma", "r,gamma,P", "P,r,gamma", "P,gamma,r", "gamma,r,P", "gamma,P,r"};
  if (std::find(std::begin(orders), std::end(orders), order) == std::end(orders)) reject("/params/order", "not an order");
  const auto& steps = array(at(doc, "", "steps"), "/steps", 3);
  Corner at_corner{0, 0, 0};
  mpq_class total = 0;
  std::size_t start = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t comma = order.find(',', start);
    const std::string component = order.substr(start, comma - start);
    start = comma + 1;
    const std::string sp = child("/steps", k);
    expect_keys(steps[k], sp, {"component", "from", "to", "bound"});
    const Corner next = flipped(at_corner, component);
    if (str(at(steps[k], sp, "component"), child(sp, "component")) != component ||
        str(at(steps[k], sp, "from"), child(sp, "from")) != label(at_corner) ||
        str(at(steps[k], sp, "to"), child(sp, "to")) != label(next))
      reject(sp, "expected the " + component + " step from " + label(at_corner));
    const mpq_class bound = step_bound(ctx.pair, d, at_corner, component, pn);
    expect_rational(at(steps[k], sp, "bound"), child(sp, "bound"), bound);
    total += bound;
    at_corner = next;
  }
  expect_point_rhs(doc, total);
  expect_lhs_is_delta(doc, ctx, interval(at(doc, "", "lhs"), "/lhs"));
}

void verify_step(const Node& doc, Context& ctx) {
  const Node& p = at(doc, "", "params");
  const std::string& component = str(at(p, "/params", "component"), "/params/component");
  if (component != "r" && component != "P" && component != "gamma") reject("/params/component", "unknown component");
  if (component == "P") expect_keys(p, "/params", {"component", "from", "to", "norm"});
  else expect_keys(p, "/params", {"component", "from", "to"});
  const Corner from = parse_corner(at(p, "/params", "from"), "/params/from");
  const Corner to = parse_corner(at(p, "/params", "to"), "/params/to");
  if ((component == "r" ? from.r : component == "P" ? from.p : from.g) != 0 || !(flipped(from, component) == to))
    reject("/params/to", "from and to must differ in " + component + " only, source to target");
  const Distances d = distances(ctx.pair);
  const mpq_class pn = component == "P" ? norm_of(d, at(p, "/params", "norm"), "/params/norm") : mpq_class(0);
  expect_point_rhs(doc, step_bound(ctx.pair, d, from, component, pn));
  const Node& lf = at(doc, "", "lhs_from");
  expect_keys(lf, "/lhs_from", {"from", "to"});
  const QStar& a = ctx.qstar(str(at(lf, "/lhs_from", "from"), "/lhs_from/from"), "/lhs_from/from");
  const QStar& b = ctx.qstar(str(at(lf, "/lhs_from", "to"), "/lhs_from/to"), "/lhs_from/to");
  if (std::count(a.same.begin(), a.same.end(), from) == 0 || std::count(b.same.begin(), b.same.end(), to) == 0)
    reject("/lhs_from", "must name Q* certificates of the corners from and to");
  check_distance(doc, a, b, same_mdp(ctx.pair, from, to), ctx.pair.source, interval(at(doc, "", "lhs"), "/lhs"));
  // the orders whose chain takes this step
  std::vector<std::string> expected;
  for (const char* order : {"r,P,gamma", "r,gamma,P", "P,r,gamma", "P,gamma,r", "gamma,r,P", "gamma,P,r"}) {
    Corner c{0, 0, 0};
    std::string o = order;
    for (std::size_t start = 0; start <= o.size();) {
      std::size_t comma = std::min(o.find(',', start), o.size());
      std::string k = o.substr(start, comma - start);
      if (k == component && c == from) expected.push_back(order);
      c = flipped(c, k);
      start = comma + 1;
    }
  }
  const auto& listed = array(at(doc, "", "orders"), "/orders", expected.size());
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (str(listed[i], child("/orders", i)) != expected[i]) reject(child("/orders", i), "expected " + expected[i]);
}

}  // namespace chk
