#include "ttql/pipeline/certify_pair.hpp"

#include <algorithm>
#include <chrono>

#include "ttql/io/coq_pair.hpp"
#include "ttql/results/paper_results.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/results/prop1.hpp"
#include "ttql/results/rates_instances.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/solve/value_iteration.hpp"

namespace ttql {
namespace {

// One distinct MDP of the cube, solved once and shared by all corners equal to it.
struct Solved {
  Mdp mdp;
  std::vector<Corner> corners;  // every corner whose MDP equals this one
  QStarCertificate cert;
  std::string file;
};

const std::array<Corner, 8> kCorners = [] {
  std::array<Corner, 8> c{};
  int k = 0;
  for (Side p : {Side::source, Side::target})
    for (Side r : {Side::source, Side::target})
      for (Side g : {Side::source, Side::target}) c[k++] = Corner{p, r, g};
  return c;
}();
constexpr Corner kSourceCorner{Side::source, Side::source, Side::source};
constexpr Corner kTargetCorner{Side::target, Side::target, Side::target};

std::string file_token(const std::string& label) {
  std::string out = label;
  for (char& c : out)
    if (c == ',') c = '-';
  return out;
}

Json q_grid(const Mdp& m, const QStarCertificate& c) {
  Json grid = Json::array();
  for (std::size_t s = 0; s < m.states; ++s) {
    Json row = Json::array();
    for (std::size_t a = 0; a < m.actions; ++a) row.push_back(interval_json(c.enclosure(s * m.actions + a)));
    grid.push_back(row);
  }
  return grid;
}

// Enclosure of ||Q*_a - Q*_b||_inf and the (s,a) where its upper end is attained.
std::pair<RatInterval, std::size_t> sup_distance(const Solved& a, const Solved& b) {
  if (&a == &b) return {RatInterval::point(0), 0};  // the same MDP: exactly zero
  RatInterval d = RatInterval::point(0);
  std::size_t arg = 0;
  for (std::size_t i = 0; i < a.cert.size(); ++i) {
    RatInterval e = abs_difference(a.cert.enclosure(i), b.cert.enclosure(i));
    if (e.hi > d.hi) arg = i;
    d = max_of(d, e);
  }
  return {d, arg};
}

// Runs the MPFR reference on one MDP for at most max_iterations and checks it against the
// certified Q*.
Json reference_check(const Solved& s, const CertifyOptions& o, const std::string& role, int max_iterations) {
  ValueIterationResult vi = value_iteration_mpfr(s.mdp, o.vi_precision, o.vi_width, max_iterations);
  for (std::size_t i = 0; i < vi.q.size(); ++i) {
    const bool agrees = s.cert.exact_q ? vi.q[i].contains((*s.cert.exact_q)[i]) : vi.q[i].intersects(s.cert.enclosure(i));
    if (!agrees)
      throw ConsistencyError("MPFR value iteration disagrees with the certified Q* of the " + role + " at (s,a) = (" +
                             std::to_string(i / s.mdp.actions) + "," + std::to_string(i % s.mdp.actions) + ")");
  }
  return Json{{"method", "mpfr-value-iteration"},
              {"precision_bits", o.vi_precision},
              {"iterations", vi.iterations},
              {"radius", rational_json(vi.radius)},
              {"width_reached", vi.width_reached},
              {"agrees", true}};
}

Json corner_json(Corner c) {
  return Json{{"P", side_name(c.p)}, {"r", side_name(c.r)}, {"gamma", side_name(c.gamma)}};
}

}  // namespace

PairResult certify_pair(const MdpPair& pair, const std::string& sha256, const CertifyOptions& options,
                        std::ostream* progress) {
  using clock = std::chrono::steady_clock;
  // 1. The distinct MDPs among the 8 corners (P_i, r_j, gamma_k).
  std::vector<Solved> solved;
  solved.reserve(8);
  std::array<std::size_t, 8> rep{};
  for (std::size_t k = 0; k < 8; ++k) {
    Mdp m = make_corner(pair, kCorners[k]);
    std::size_t found = solved.size();
    for (std::size_t j = 0; j < solved.size(); ++j)
      if (solved[j].mdp == m) found = j;
    if (found == solved.size()) solved.push_back(Solved{std::move(m), {}, {}, {}});
    solved[found].corners.push_back(kCorners[k]);
    rep[k] = found;
  }
  auto index_of = [&](Corner c) {
    for (std::size_t k = 0; k < 8; ++k)
      if (kCorners[k] == c) return rep[k];
    return std::size_t{0};
  };
  const std::size_t src = index_of(kSourceCorner), tgt = index_of(kTargetCorner);

  // 2. Certify Q* of each distinct MDP, spread over the cores.
  std::vector<double> solve_ms(solved.size());
  parallel_for(solved.size(), default_workers(), [&](std::size_t j) {
    auto t0 = clock::now();
    solved[j].cert = certify_qstar(solved[j].mdp, options.mode, options.exact_witness_max_chars);
    solve_ms[j] = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  });
  for (std::size_t j = 0; j < solved.size(); ++j) {
    Solved& s = solved[j];
    s.file = j == src ? "qstar-source.json" : j == tgt ? "qstar-target.json" : "qstar-" + file_token(s.corners[0].label()) + ".json";
    if (progress)
      *progress << "ttql-certify: Q* of " << s.corners[0].label() << " (" << s.mdp.states << "x" << s.mdp.actions
                << ", " << s.cert.method << ") certified in " << static_cast<long>(solve_ms[j]) << " ms\n";
  }

  // 3. Reference value iteration on the pair's own two MDPs, one per core, where the
  // iterations its stopping rule needs (predicted from gamma, ||r|| and the width) fit the budget.
  std::vector<Json> references(solved.size());
  Json skipped = Json::array();  // checks not made, and why (summary.json)
  std::vector<std::size_t> reference_targets;
  std::vector<int> vi_cap;
  for (std::size_t j : src == tgt ? std::vector<std::size_t>{src} : std::vector<std::size_t>{src, tgt}) {
    const std::string role = j == src ? "source" : "target";
    const std::uint64_t needed = value_iteration_iterations_needed(solved[j].mdp, options.vi_precision, options.vi_width);
    if (progress)
      *progress << "ttql-certify: MPFR value iteration for " << role << " needs about " << needed
                << " iterations (budget " << options.vi_budget << ")\n";
    if (needed > options.vi_budget) {
      skipped.push_back(Json{{"check", "mpfr-value-iteration reference of the " + role},
                             {"reason", "its stopping rule needs about " + std::to_string(needed) +
                                            " iterations (gamma, ||r|| and --vi-width), above --vi-budget " +
                                            std::to_string(options.vi_budget)}});
      continue;
    }
    reference_targets.push_back(j);
    // a margin past the prediction for the checks every 10 iterations and rounding
    vi_cap.push_back(static_cast<int>(std::min<std::uint64_t>({options.vi_budget, needed + needed / 10 + 20, 1u << 30})));
  }
  std::vector<double> vi_ms(reference_targets.size());
  parallel_for(reference_targets.size(), default_workers(), [&](std::size_t k) {
    const std::size_t j = reference_targets[k];
    auto t0 = clock::now();
    references[j] = reference_check(solved[j], options, j == src ? "source" : "target", vi_cap[k]);
    vi_ms[k] = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  });
  if (progress)
    for (std::size_t k = 0; k < reference_targets.size(); ++k)
      *progress << "ttql-certify: MPFR value iteration agrees for " << (reference_targets[k] == src ? "source" : "target")
                << " (" << references[reference_targets[k]]["iterations"] << " iterations, " << static_cast<long>(vi_ms[k])
                << " ms)\n";

  std::vector<Instance> instances;
  const PairDistances distances = measure_distances(pair);
  // 4. qstar: source, target, then the auxiliary MDPs that are neither.
  auto qstar_instance = [&](std::size_t j, const std::string& role) {
    const Solved& s = solved[j];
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
                      {"q", q_grid(s.mdp, s.cert)},
                      {"witness", witness}};
    if (!references[j].is_null()) in.details["reference"] = references[j];
    in.file = role == "source" ? "qstar-source.json" : role == "target" ? "qstar-target.json" : s.file;
    instances.push_back(std::move(in));
  };
  qstar_instance(src, "source");
  qstar_instance(tgt, "target");
  for (std::size_t j = 0; j < solved.size(); ++j)
    if (j != src && j != tgt) qstar_instance(j, "auxiliary");
  auto cert_file = [&](std::size_t j) { return j == src ? std::string("qstar-source.json") : j == tgt ? std::string("qstar-target.json") : solved[j].file; };

  // 5. delta.
  auto [delta, delta_arg] = sup_distance(solved[src], solved[tgt]);
  {
    Instance in;
    in.theorem = "delta";
    in.params = Json::object();
    in.statement = "Delta(M1,M2) = ||Q1* - Q2*||_inf lies in lhs (rhs repeats it)";
    in.lhs = delta;
    in.rhs = delta;
    in.verdict = Verdict::holds;
    in.details = Json{{"lhs_from", Json{{"source", cert_file(src)}, {"target", cert_file(tgt)}}},
                      {"same_mdp", src == tgt},
                      {"argmax", {delta_arg / pair.source.actions, delta_arg % pair.source.actions}},
                      {"exact", delta.is_point()}};
    in.file = "delta.json";
    instances.push_back(std::move(in));
  }

  // 6. prop1 over Omega x both norms.
  const Side sides[2] = {Side::source, Side::target};
  auto idx = [](Side s) { return s == Side::source ? "1" : "2"; };
  for (PNorm norm : {PNorm::induced, PNorm::entrywise})
    for (Side gp : sides)
      for (Side gpp : sides)
        for (Side rp : sides)
          for (Side rpp : sides) {
            Prop1Bound b = prop1_rhs(pair, distances, gp, gpp, rp, rpp, norm);
            Instance in;
            in.theorem = "prop1";
            in.params = Json{{"gamma_p", side_name(gp)}, {"gamma_pp", side_name(gpp)}, {"r_p", side_name(rp)},
                             {"r_pp", side_name(rpp)}, {"norm", pnorm_name(norm)}};
            in.statement = std::string("Delta(M1,M2) <= ||r1-r2||/(1-gamma_") + idx(gp) + ") + gamma_" + idx(gpp) +
                           " ||r_" + idx(rp) + "|| / (1-gamma_" + idx(gpp) + ")^2 ||P1-P2||_" + pnorm_name(norm) +
                           " + |gamma1-gamma2| / ((1-gamma1)(1-gamma2)) ||r_" + idx(rpp) + "||";
            in.lhs = delta;
            in.rhs = RatInterval::point(b.total);
            in.verdict = decide_less_equal(in.lhs, in.rhs);
            in.details = Json{
                {"terms", Json{{"reward_distance", rational_json(distances.reward)},
                               {"transition_distance", rational_json(distances.transition(norm))},
                               {"reward_term", rational_json(b.reward_term)},
                               {"transition_term", rational_json(b.transition_term)},
                               {"gamma_term", rational_json(b.gamma_term)}}},
                {"lhs_from", "delta.json"}};
            in.file = std::string("prop1-g") + idx(gp) + "-g" + idx(gpp) + "-r" + idx(rp) + "-r" + idx(rpp) + "-" +
                      pnorm_name(norm) + ".json";
            instances.push_back(std::move(in));
          }

  // 7. prop1.chain: the proof's triangle inequality along each order, both norms.
  for (PNorm norm : {PNorm::induced, PNorm::entrywise})
    for (const auto& order : all_orders()) {
      Corner at = kSourceCorner;
      mpq_class total = 0;
      Json steps = Json::array();
      for (Component c : order) {
        Corner next = flip(at, c);
        mpq_class bound = step_bound(pair, distances, at, c, norm);
        total += bound;
        steps.push_back(Json{{"component", component_name(c)}, {"from", at.label()}, {"to", next.label()},
                             {"bound", rational_json(bound)}});
        at = next;
      }
      Instance in;
      in.theorem = "prop1.chain";
      in.params = Json{{"order", order_name(order)}, {"norm", pnorm_name(norm)}};
      in.statement = "Delta(M1,M2) <= sum of the three one-component bounds along the order " + order_name(order) +
                     " (||P1-P2|| read as " + pnorm_name(norm) + ")";
      in.lhs = delta;
      in.rhs = RatInterval::point(total);
      in.verdict = decide_less_equal(in.lhs, in.rhs);
      in.details = Json{{"steps", steps}, {"lhs_from", "delta.json"}};
      std::string token = order_name(order);
      for (char& ch : token)
        if (ch == ',') ch = '-';
      in.file = "prop1.chain-" + token + "-" + pnorm_name(norm) + ".json";
      instances.push_back(std::move(in));
    }

  // 8. prop1.step: each edge of the cube, i.e. each pair of MDPs differing in one component.
  for (Component c : {Component::r, Component::P, Component::gamma})
    for (Corner from : kCorners) {
      const bool starts_at_source = (c == Component::r && from.r == Side::source) ||
                                    (c == Component::P && from.p == Side::source) ||
                                    (c == Component::gamma && from.gamma == Side::source);
      if (!starts_at_source) continue;
      const Corner to = flip(from, c);
      const std::size_t a = index_of(from), b = index_of(to);
      auto [dist, arg] = sup_distance(solved[a], solved[b]);
      Json orders = Json::array();
      for (const auto& order : all_orders()) {
        Corner at = kSourceCorner;
        for (Component k : order) {
          if (k == c && at == from) orders.push_back(order_name(order));
          at = flip(at, k);
        }
      }
      std::vector<PNorm> norms = c == Component::P ? std::vector<PNorm>{PNorm::induced, PNorm::entrywise}
                                                   : std::vector<PNorm>{PNorm::induced};
      for (PNorm norm : norms) {
        Instance in;
        in.theorem = "prop1.step";
        in.params = Json{{"component", component_name(c)}, {"from", from.label()}, {"to", to.label()}};
        if (c == Component::P) in.params["norm"] = pnorm_name(norm);
        in.statement = std::string("||Q*(") + from.label() + ") - Q*(" + to.label() + ")||_inf <= the " +
                       component_name(c) + "-step bound cited from Csaji (2008)";
        in.lhs = dist;
        in.rhs = RatInterval::point(step_bound(pair, distances, from, c, norm));
        in.verdict = decide_less_equal(in.lhs, in.rhs);
        in.details = Json{{"lhs_from", Json{{"from", cert_file(a)}, {"to", cert_file(b)}}},
                          {"same_mdp", a == b},
                          {"argmax", {arg / pair.source.actions, arg % pair.source.actions}},
                          {"orders", orders}};
        in.file = std::string("prop1.step-") + component_name(c) + "-" + file_token(from.label()) +
                  (c == Component::P ? std::string("-") + pnorm_name(norm) : std::string()) + ".json";
        instances.push_back(std::move(in));
      }
    }

  // 9. The rates results for this pair: c = gamma_target * beta*.
  std::vector<std::pair<RateSeries, std::string>> rate_series;  // with the beta* it came from
  if (options.rates) {
    std::vector<std::pair<mpq_class, std::string>> betas{{1, "1"}};
    // MNE(Q_0 = 0) = max |Q2*|; beta* = Delta / MNE, rounded up (a larger beta* is a weaker hypothesis).
    mpq_class mne_lo = 0;
    for (std::size_t i = 0; i < solved[tgt].cert.size(); ++i) {
      const RatInterval e = solved[tgt].cert.enclosure(i);
      mne_lo = std::max(mne_lo, e.lo > 0 ? e.lo : e.hi < 0 ? mpq_class(-e.hi) : mpq_class(0));
    }
    if (mne_lo > 0) betas.emplace_back(round_to_decimal(delta.hi / mne_lo, 3, Rounding::up), "delta/mne(0)");
    for (const auto& b : options.extra_betas) betas.emplace_back(b, "given");
    const std::vector<std::uint64_t> ns = parse_n_range(options.rates_n);
    RatesOptions ro;
    ro.precision = options.rates_precision;
    std::vector<mpq_class> seen;
    const mpq_class c_max(mpz_class(std::to_string(kMaxRatesC), 10));
    for (const auto& [beta, origin] : betas) {
      const mpq_class c = pair.target.gamma * beta;
      if (std::find(seen.begin(), seen.end(), c) != seen.end()) continue;  // same c, same instances
      seen.push_back(c);
      if (c > c_max) {  // the rates certificates' range (docs/rates.md)
        skipped.push_back(Json{{"check", "rates results for beta* " + origin},
                               {"reason", "c = gamma * beta* is above 10^15, the largest the rates certificates take"}});
        if (progress) *progress << "ttql-certify: rates results for beta* " << origin << " skipped: c above 10^15\n";
        continue;
      }
      for (auto& series : decide_rates(DiscountedRatios{c, {}}, ns, ro)) rate_series.emplace_back(std::move(series), origin);
    }
    if (progress) *progress << "ttql-certify: rates results decided for " << betas.size() << " values of beta*\n";
  }

  // 10. Documents.
  CertHeader header{sha256, pair.name, pair.normalized};
  const bool unit_rewards = rewards_in_unit_interval(pair.source) && rewards_in_unit_interval(pair.target);
  PairResult result;
  if (!unit_rewards)
    result.warnings.push_back("rewards outside [0, 1] (the paper's standing assumption, used by Theorem 1's Hoeffding step): "
                              "Theorem 1's bound is not covered for this pair");
  Json assumptions{{"rewards_in_unit_interval", Json{{"source", rewards_in_unit_interval(pair.source)},
                                                     {"target", rewards_in_unit_interval(pair.target)}}},
                   {"affects", unit_rewards ? Json::array()
                                            : Json::array({"thm1: the paper's Hoeffding step assumes rewards in [0,1]; "
                                                           "its bound is not covered for this pair"})},
                   {"unaffected", Json::array({"qstar", "delta", "prop1", "prop1.chain", "prop1.step"})}};
  for (const auto& in : instances) result.files.emplace_back(in.file, dump_document(certificate_json(header, in)));
  Json rate_rows = Json::array();
  std::vector<RateSeries> decided_series;
  for (const auto& [series, origin] : rate_series) {
    const std::string file = rate_file_name(series);
    Json cert = rate_certificate_json(series, options.rates_precision, file, false);  // keep certs/ small
    cert["params"]["beta_star"] = origin;
    result.files.emplace_back(file, dump_document(cert));
    for (auto row : rate_summary_rows(series, file)) {
      row["params"]["beta_star"] = origin;
      rate_rows.push_back(row);
    }
    decided_series.push_back(series);
    result.rates.push_back(PairRates{series, origin});
  }
  if (options.coq) add_pair_coq_scripts(pair, instances, rate_series, result.files, result.coq_notes);
  result.summary = summary_json(header, instances, Json{{"assumptions", assumptions}});
  // The headline counts cover every decided instance, the rates rows included.
  const std::vector<ResultTally> tallies = tally_results(instances, decided_series);
  const ResultTally all = total_tally(tallies);
  result.summary["counts"] = Json{{"holds", all.holds}, {"violated", all.violated}, {"undecided", all.undecided}};
  if (options.rates) result.summary["rates_n_evaluated"] = format_n_grid(parse_n_range(options.rates_n));
  result.summary["rates"] = rate_rows;
  if (!skipped.empty()) result.summary["skipped"] = skipped;
  result.files.emplace_back("summary.json", dump_document(result.summary));
  result.instances = std::move(instances);
  return result;
}

}  // namespace ttql
