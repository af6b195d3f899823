#include "ttql/sim/audit.hpp"

#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <algorithm>

#include "ttql/sim/audit_verdicts.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/rates/rates.hpp"
#include "ttql/rates/rates_instances.hpp"
#include "ttql/core/decide.hpp"
#include "ttql/core/outward_double.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/real_interval.hpp"

namespace ttql {
namespace {

using Bounds = DoubleBounds;
Bounds to_doubles(const Real& x) { return outward_doubles(x); }


// What one run shows at one grid point.
enum class Outcome : char { hypothesis_fails, hypothesis_undecided, within, violated, undecided };

struct RunOutcomes {
  std::vector<Outcome> at[2];  // per bound (printed, corrected), per grid point
  std::vector<double> ratio[2];
};

// The two right-hand sides alpha_n E_1 + scale sqrt(log_term S_n / 2), enclosed: the printed
// (scale 1, log_term ln(1/delta)) and the corrected (the range, ln(2 |S||A| / delta)).
struct BoundConstants {
  Bounds scale, log_term;
};

// Upper and lower bounds on one right-hand side.
Bounds rhs_bounds(const BoundConstants& k, const Bounds& alpha, const ErrorBounds& e1, const Bounds& s) {
  return thm1_rhs_bounds(alpha, {e1.lower, e1.upper}, k.scale, k.log_term, s);
}

Outcome outcome_of(Verdict v) {
  switch (v) {
    case Verdict::holds: return Outcome::within;
    case Verdict::violated: return Outcome::violated;
    case Verdict::undecided: break;
  }
  return Outcome::undecided;
}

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
  for (std::size_t i = 0; target_cert.exact_q && i < target_cert.size(); ++i) {
    const Bounds e = outward_doubles((*target_cert.exact_q)[i]);
    qstar.lo[i] = e.lo;
    qstar.hi[i] = e.hi;
  }
  std::vector<double> q_source;
  double mnbe_source = 0;
  if (cfg.rule != TargetRule::q_learning) {
    const QStarCertificate c = certify_qstar(pair.source, SolveMode::automatic);
    for (std::size_t k = 0; k < c.size(); ++k) q_source.push_back(to_double_nearest(qstar_value(c, k)));
    result.delta = mne_bounds(q_source, qstar);
    mnbe_source = mnbe(model, q_source);
  }
  const std::uint64_t N = cfg.ns.back();
  const Bounds gamma = outward_doubles(target.gamma);
  result.pairs = target.real_pairs();  // the union bound runs over the real entries: aliases are copies
  const auto [r_min, r_max] = std::minmax_element(target.reward.begin(), target.reward.end());
  result.range = target.gamma * (*r_max - *r_min) / (1 - target.gamma);
  const Bounds range = outward_doubles(result.range);
  const BoundConstants bounds[2] = {
      {{1, 1}, to_doubles(log(Real(1 / cfg.delta, cfg.precision)))},
      {range, to_doubles(log(Real(2 * rational_from_u64(result.pairs) / cfg.delta, cfg.precision)))}};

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
    RunOutcomes out;
    for (int b = 0; b < 2; ++b) out.at[b].resize(cfg.ns.size()), out.ratio[b].assign(cfg.ns.size(), 0);
    const ErrorBounds e1 = rec[1].error;
    // beta_n of the step from n to n + 1 (1 where it did not transfer).
    auto beta_at = [&rec](std::uint64_t n) {
      const StepRecord& b = rec[n];
      return b.transferred ? Bounds{b.beta_lower, b.beta_upper} : Bounds{1, 1};
    };
    const std::vector<AlphaSBounds> rates = alpha_s_bounds(gamma, cfg.ns, beta_at);
    Outcome hypothesis = Outcome::within;  // over beta_i, i < n
    std::size_t g = 0;
    for (std::uint64_t n = 1; n <= N && g < cfg.ns.size(); ++n) {
      if (n == cfg.ns[g]) {
        Bounds a = rates[g].alpha, sv = rates[g].s;
        if (cfg.rule == TargetRule::q_learning) {
          if (a.lo > mpfr_alpha[g].hi || mpfr_alpha[g].lo > a.hi || sv.lo > mpfr_s[g].hi || mpfr_s[g].lo > sv.hi)
            throw ConsistencyError("audit: the double recurrences for alpha_n, S_n disagree with MPFR at n = " +
                                   std::to_string(n));
          a = {std::max(a.lo, mpfr_alpha[g].lo), std::min(a.hi, mpfr_alpha[g].hi)};
          sv = {std::max(sv.lo, mpfr_s[g].lo), std::min(sv.hi, mpfr_s[g].hi)};
        }
        const ErrorBounds en = rec[n].error;
        for (int b = 0; b < 2; ++b) {
          const Bounds rhs = rhs_bounds(bounds[b], a, e1, sv);
          if (hypothesis != Outcome::within) out.at[b][g] = hypothesis;
          else out.at[b][g] = outcome_of(decide_less_equal(Bounds{en.lower, en.upper}, rhs));
          out.ratio[b][g] = quotient_upper(en.upper, rhs.lo);
        }
        ++g;
      }
      // Theorem 1 assumes beta_n <= 1 (and beta_n >= 0 holds by definition).
      const Bounds beta = beta_at(n);
      if (beta.lo > 1 || beta.hi < 0) hypothesis = Outcome::hypothesis_fails;
      else if ((beta.hi > 1 || beta.lo < 0) && hypothesis == Outcome::within) hypothesis = Outcome::hypothesis_undecided;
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
      row.hypothesis_undecided += o.at[0][g] == Outcome::hypothesis_undecided;
      row.hypothesis_holds += o.at[0][g] == Outcome::within || o.at[0][g] == Outcome::violated || o.at[0][g] == Outcome::undecided;
      for (int b = 0; b < 2; ++b) {
        BoundTest& t = b == 0 ? row.printed : row.corrected;
        t.violations += o.at[b][g] == Outcome::violated;
        t.undecided += o.at[b][g] == Outcome::undecided;
        if (o.at[b][g] == Outcome::within || o.at[b][g] == Outcome::violated || o.at[b][g] == Outcome::undecided)
          t.max_ratio = std::max(t.max_ratio, o.ratio[b][g]);
      }
    }
    result.rows.push_back(row);
  }
  decide_audit_verdicts(result.rows, &AuditRow::printed, cfg.delta, cfg.alpha);
  decide_audit_verdicts(result.rows, &AuditRow::corrected, cfg.delta, cfg.alpha);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace ttql
