#include "ttql/sim/audit.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "ttql/results/binomial.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/results/rates.hpp"
#include "ttql/results/rates_instances.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/real_interval.hpp"
#include "ttql/core/rounding.hpp"

namespace ttql {
namespace {

using Bounds = DoubleBounds;
Bounds to_doubles(const Real& x) { return outward_doubles(x); }


// What one run shows at one grid point.
enum class Outcome : char { hypothesis_fails, hypothesis_undecided, within, violated, undecided };

struct RunOutcomes {
  std::vector<Outcome> at;  // per grid point
  std::vector<double> ratio;
};

}  // namespace

const char* audit_rule_name(TargetRule r) {
  switch (r) {
    case TargetRule::no_safe: return "ttql";
    case TargetRule::mnbe_safe: return "ttql-safe";
    default: return rule_name(r);
  }
}

AuditResult run_thm1_audit(const MdpPair& pair, const std::string& sha, const AuditConfig& cfg, std::ostream* progress) {
  if (cfg.runs < 1 || cfg.runs > 100000) throw std::invalid_argument("--runs must be in [1, 100000]");
  if (cfg.ns.empty()) throw std::invalid_argument("the n grid is empty");
  if (cfg.ns.back() > 10000000) throw std::invalid_argument("n above 10^7 is not supported by the audit");
  if (cfg.delta <= 0 || cfg.delta >= 1) throw std::invalid_argument("--delta must be in (0, 1)");
  if (cfg.alpha <= 0 || cfg.alpha >= 1) throw std::invalid_argument("--alpha must be in (0, 1)");
  const auto started = std::chrono::steady_clock::now();
  AuditResult result;
  result.config = cfg;
  result.pair_name = pair.name;
  result.input_sha256 = sha;

  const Mdp& target = pair.target;
  const SimModel model = make_sim_model(target);
  const QStarCertificate target_cert = certify_qstar(target, SolveMode::automatic);
  // Q* itself where it was solved exactly, not a rounded witness: then a checker can re-derive
  // every count (ttql-check --rerun, docs/certificate-spec.md).
  auto qstar_value = [](const QStarCertificate& c, std::size_t i) { return c.exact_q ? (*c.exact_q)[i] : c.q_hat(i); };
  QStarBounds qstar = qstar_bounds(target_cert);
  for (std::size_t i = 0; target_cert.exact_q && i < target_cert.size(); ++i)
    qstar.lo[i] = to_double_down((*target_cert.exact_q)[i]), qstar.hi[i] = to_double_up((*target_cert.exact_q)[i]);
  std::vector<double> q_source;
  double mnbe_source = 0;
  if (cfg.rule != TargetRule::q_learning) {
    const QStarCertificate c = certify_qstar(pair.source, SolveMode::automatic);
    for (std::size_t k = 0; k < c.size(); ++k) q_source.push_back(to_double_nearest(qstar_value(c, k)));
    result.delta = mne_bounds(q_source, qstar);
    mnbe_source = mnbe(model, q_source);
  }
  const std::uint64_t N = cfg.ns.back();
  const Bounds gamma{to_double_down(target.gamma), to_double_up(target.gamma)};
  const Bounds log_inv_delta = to_doubles(log(Real(1 / cfg.delta, cfg.precision)));

  // Q-learning (beta = 1): alpha_n and S_n at c = gamma from the certified MPFR evaluator,
  // which the per-run double recurrences must agree with.
  std::vector<Bounds> mpfr_alpha(cfg.ns.size()), mpfr_s(cfg.ns.size());
  if (cfg.rule == TargetRule::q_learning) {
    std::size_t i = 0;
    sweep_rates(DiscountedRatios{target.gamma, {}}, cfg.ns, cfg.precision, false, [&](std::uint64_t, const RateValues& v) {
      mpfr_alpha[i] = to_doubles(v.alpha);
      mpfr_s[i++] = to_doubles(v.s);
    });
  }

  std::vector<RunOutcomes> outcomes(cfg.runs);
  std::mutex lock;
  std::size_t done = 0;
  std::vector<double> q0(model.pairs(), to_double_nearest(cfg.q0));
  if (cfg.q0_qstar)
    for (std::size_t i = 0; i < q0.size(); ++i) q0[i] = to_double_nearest(qstar_value(target_cert, i));
  parallel_for(cfg.runs, default_workers(), [&](std::size_t r) {
    RunConfig rc;
    rc.seed = run_seed(cfg.seed, r);
    rc.steps = N;
    rc.step_size = cfg.step_size;
    rc.rule = cfg.rule;
    rc.q0 = q0;
    rc.q_source = q_source.empty() ? nullptr : &q_source;
    rc.record_mnbe = false;
    const std::vector<StepRecord> rec = run_ttql(model, qstar, rc, mnbe_source);
    RunOutcomes out{std::vector<Outcome>(cfg.ns.size()), std::vector<double>(cfg.ns.size(), 0)};
    UpwardRoundingScope up;
    const ErrorBounds e1 = rec[1].error;
    Bounds alpha{1, 1}, s{1, 1};  // alpha_1 = 1, S_1 = w_0(1)^2 = 1
    Outcome hypothesis = Outcome::within;  // over beta_i, i < n
    std::size_t g = 0;
    for (std::uint64_t n = 1; n <= N && g < cfg.ns.size(); ++n) {
      if (n == cfg.ns[g]) {
        Bounds a = alpha, sv = s;
        if (cfg.rule == TargetRule::q_learning) {
          if (a.lo > mpfr_alpha[g].hi || mpfr_alpha[g].lo > a.hi || sv.lo > mpfr_s[g].hi || mpfr_s[g].lo > sv.hi)
            throw ConsistencyError("audit: the double recurrences for alpha_n, S_n disagree with MPFR at n = " +
                                   std::to_string(n));
          a = {std::max(a.lo, mpfr_alpha[g].lo), std::min(a.hi, mpfr_alpha[g].hi)};
          sv = {std::max(sv.lo, mpfr_s[g].lo), std::min(sv.hi, mpfr_s[g].hi)};
        }
        const double rhs_hi = add_up(mul_up(a.hi, e1.upper), std::sqrt(div_up(mul_up(log_inv_delta.hi, sv.hi), 2)));
        const double rhs_lo = add_down(mul_down(a.lo, e1.lower), sqrt_down(div_down(mul_down(log_inv_delta.lo, sv.lo), 2)));
        const ErrorBounds en = rec[n].error;
        if (hypothesis != Outcome::within) out.at[g] = hypothesis;
        else out.at[g] = en.lower > rhs_hi ? Outcome::violated : en.upper <= rhs_lo ? Outcome::within : Outcome::undecided;
        out.ratio[g] = rhs_lo > 0 ? div_up(en.upper, rhs_lo) : INFINITY;
        ++g;
      }
      // beta_n and c_n = gamma beta_n, for the step from n to n + 1.
      const StepRecord& b = rec[n];
      Bounds beta = b.transferred ? Bounds{b.beta_lower, b.beta_upper} : Bounds{1, 1};
      if (beta.lo > 1 || beta.hi < 0) hypothesis = Outcome::hypothesis_fails;
      else if ((beta.hi > 1 || beta.lo < 0) && hypothesis == Outcome::within) hypothesis = Outcome::hypothesis_undecided;
      const Bounds c{mul_down(gamma.lo, std::max(beta.lo, 0.0)), mul_up(gamma.hi, beta.hi)};
      const double m = static_cast<double>(n), m1 = m + 1;
      const Bounds ratio{div_down(add_down(m, c.lo), m1), div_up(add_up(m, c.hi), m1)};
      alpha = {mul_down(alpha.lo, ratio.lo), mul_up(alpha.hi, ratio.hi)};
      s = {add_down(div_down(1, mul_up(m1, m1)), mul_down(mul_down(ratio.lo, ratio.lo), s.lo)),
           add_up(div_up(1, mul_down(m1, m1)), mul_up(mul_up(ratio.hi, ratio.hi), s.hi))};
    }
    outcomes[r] = std::move(out);
    std::lock_guard<std::mutex> guard(lock);
    ++done;
    if (progress && (done % std::max<std::size_t>(1, cfg.runs / 20) == 0 || done == cfg.runs))
      *progress << "ttql-certify audit: " << done << "/" << cfg.runs << " runs ("
                << static_cast<long>(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count())
                << " s)\n";
  });

  for (std::size_t g = 0; g < cfg.ns.size(); ++g) {
    AuditRow row;
    row.n = cfg.ns[g];
    for (const auto& o : outcomes) {
      switch (o.at[g]) {
        case Outcome::hypothesis_fails: break;
        case Outcome::hypothesis_undecided: ++row.hypothesis_undecided; break;
        case Outcome::within: ++row.hypothesis_holds; break;
        case Outcome::violated: ++row.hypothesis_holds, ++row.violations; break;
        case Outcome::undecided: ++row.hypothesis_holds, ++row.undecided; break;
      }
      if (o.at[g] == Outcome::within || o.at[g] == Outcome::violated || o.at[g] == Outcome::undecided)
        row.max_ratio = std::max(row.max_ratio, o.ratio[g]);
    }
    const std::size_t m = row.hypothesis_holds, k_lo = row.violations, k_hi = row.violations + row.undecided;
    if (m == 0) {
      row.verdict = "no-runs";
      row.rate = RatInterval{0, 1};
    } else {
      row.rate = RatInterval{clopper_pearson(k_lo, m, cfg.alpha).lo, clopper_pearson(k_hi, m, cfg.alpha).hi};
      if (clopper_pearson_lower_exceeds(k_lo, m, cfg.alpha, cfg.delta)) row.verdict = "violated";
      else if (!clopper_pearson_lower_exceeds(k_hi, m, cfg.alpha, cfg.delta)) row.verdict = "consistent";
      else row.verdict = "undecided";
    }
    result.rows.push_back(row);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

std::string audit_rerun_command(const AuditConfig& c, const std::string& input_path) {
  const bool plain = input_path.find_first_not_of(
                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-/+") == std::string::npos;
  std::string quoted = "'";
  for (char ch : input_path) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  quoted += "'";
  std::ostringstream o;
  o << "ttql-certify audit " << (plain && !input_path.empty() ? input_path : quoted) << " --runs " << c.runs << " --n "
    << format_n_grid(c.ns) << " --delta " << to_rational_string(c.delta) << " --alpha " << to_rational_string(c.alpha)
    << " --rule " << audit_rule_name(c.rule) << " --step-size " << step_size_name(c.step_size) << " --seed " << c.seed
    << " --q0 " << (c.q0_qstar ? std::string("qstar") : to_rational_string(c.q0));
  return o.str();
}

Json audit_certificate_json(const AuditResult& r, const std::string& input_path) {
  const AuditConfig& c = r.config;
  Json ns = Json::array(), rows = Json::array();
  for (auto n : c.ns) ns.push_back(n);
  for (const auto& row : r.rows)
    rows.push_back(Json{{"n", row.n},
                        {"hypothesis_holds", row.hypothesis_holds},
                        {"hypothesis_undecided", row.hypothesis_undecided},
                        {"violations", row.violations},
                        {"undecided", row.undecided},
                        {"rate", interval_json(row.rate)},
                        {"verdict", row.verdict}});
  return Json{{"format", kCertFormat},
              {"tool", std::string("ttql-certify ") + TTQL_VERSION},
              {"input", Json{{"sha256", r.input_sha256}, {"name", r.pair_name}}},
              {"theorem", "thm1.audit"},
              {"params",
               Json{{"rule", audit_rule_name(c.rule)},
                    {"step_size", step_size_name(c.step_size)},
                    {"runs", c.runs},
                    {"delta", to_rational_string(c.delta)},
                    {"alpha", to_rational_string(c.alpha)},
                    {"seed", c.seed},
                    {"run_seed", "run r (0-based) uses xoshiro256** seeded by splitmix64(seed + r)"},
                    {"q0", c.q0_qstar ? std::string("qstar") : to_rational_string(c.q0)},
                    {"n", ns}}},
              {"statement",
               "per n: among runs with 0 <= beta_i <= 1 for all i < n, the rate of E_n > alpha_n E_1 + "
               "sqrt(ln(1/delta) S_n / 2) is at most delta (Theorem 1); verdict 'violated' iff the "
               "Clopper-Pearson interval's lower end exceeds delta, i.e. P(X >= violations | rate = delta) < alpha/2"},
              {"delta_mne_source", Json{{"lower", r.delta.lower}, {"upper", r.delta.upper}}},
              {"rows", rows},
              {"rerun", audit_rerun_command(c, input_path)}};
}

std::string audit_table(const AuditResult& r) {
  std::ostringstream o;
  o << std::left << std::setw(10) << "n" << std::setw(12) << "hyp.holds" << std::setw(12) << "violations" << std::setw(11)
    << "undecided" << std::setw(28) << "rate (95% Clopper-Pearson)" << std::setw(14) << "max E_n/rhs"
    << "verdict\n";
  for (const auto& row : r.rows) {
    std::ostringstream ci, ratio;
    ci << "[" << std::setprecision(4) << row.rate.lo.convert_to<double>() << ", " << row.rate.hi.convert_to<double>() << "]";
    ratio << std::setprecision(4) << row.max_ratio;
    o << std::setw(10) << row.n << std::setw(12) << row.hypothesis_holds << std::setw(12) << row.violations << std::setw(11)
      << row.undecided << std::setw(28) << ci.str() << std::setw(14) << ratio.str() << row.verdict << "\n";
  }
  o << r.config.runs << " runs, rule " << audit_rule_name(r.config.rule) << ", delta = " << to_rational_string(r.config.delta)
    << ", seed " << r.config.seed << ", " << std::fixed << std::setprecision(1) << r.seconds << " s\n";
  return o.str();
}

}  // namespace ttql
