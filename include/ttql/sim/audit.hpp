// The Theorem 1 audit: R independent TTQL (or Q-learning) runs on a pair's target MDP,
// and at each n of a grid, how often E_n exceeds the theorem's right-hand side
//   alpha_n E_1 + sqrt(ln(1/delta) S_n / 2),   c_i = gamma * beta_i from the run itself,
// among the runs that satisfy the hypothesis 0 <= beta_i <= 1 (i < n). The theorem claims
// a rate of at most delta; the verdict per n is a Clopper-Pearson test of that claim.
#pragma once
#include "ttql/core/rational.hpp"

#include <cstdint>
#include <ostream>
#include <vector>

#include "ttql/results/certificate.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/sim/run.hpp"

namespace ttql {

struct AuditConfig {
  std::size_t runs = 100;
  std::vector<std::uint64_t> ns;  // ascending, >= 1
  Rational delta{1, 20};
  Rational alpha{1, 20};         // 1 - confidence of the Clopper-Pearson intervals
  TargetRule rule = TargetRule::q_learning;
  StepSize step_size = StepSize::analysis;
  std::uint64_t seed = 1;         // run r uses run_seed(seed, r)
  Rational q0 = 0;               // Q_0(s, a) for every (s, a) ...
  bool q0_qstar = false;          // ... or Q_0 = the target's certified Q*, rounded to doubles
  unsigned precision = 128;       // of the MPFR evaluators
};

struct AuditRow {
  std::uint64_t n = 0;
  std::size_t hypothesis_holds = 0;      // runs certified to satisfy 0 <= beta_i <= 1 for i < n
  std::size_t hypothesis_undecided = 0;  // runs whose beta bounds straddle 0 or 1
  std::size_t violations = 0;            // certified E_n > rhs, among hypothesis_holds
  std::size_t undecided = 0;             // E_n and rhs enclosures overlap
  RatInterval rate;                      // Clopper-Pearson interval of the violation rate
  std::string verdict;                   // consistent | violated | undecided | no-runs
  double max_ratio = 0;                  // max over runs of E_n / rhs (upper / lower bounds)
};

struct AuditResult {
  AuditConfig config;
  std::string pair_name, input_sha256;
  ErrorBounds delta{0, 0};  // MNE(Q_source) for the transfer rules
  std::vector<AuditRow> rows;
  double seconds = 0;
};

// Throws std::invalid_argument on a bad configuration and ConsistencyError (errors.hpp)
// if the double recurrences and the MPFR evaluator of alpha_n, S_n disagree.
AuditResult run_thm1_audit(const MdpPair& pair, const std::string& input_sha256, const AuditConfig& config,
                           std::ostream* progress);

// The rule's name in thm1.audit certificates, their rerun lines and file names: no_safe and
// mnbe_safe keep the names "ttql" and "ttql-safe" they had when the format was fixed (both
// are accepted by parse_rule); the other rules use rule_name.
const char* audit_rule_name(TargetRule r);

// The command that reproduces an audit, runnable as written (the input as `input_path`).
std::string audit_rerun_command(const AuditConfig& config, const std::string& input_path);

// The thm1.audit certificate; its "rerun" field names the input as `input_path`.
Json audit_certificate_json(const AuditResult& r, const std::string& input_path);
std::string audit_table(const AuditResult& r);

}  // namespace ttql
