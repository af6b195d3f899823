// The Theorem 1 audit: R independent TTQL (or Q-learning) runs on a pair's target MDP,
// and at each n of a grid, how often E_n exceeds each of two right-hand sides
//   printed:   alpha_n E_1 + sqrt(ln(1/delta) S_n / 2),
//   corrected: alpha_n E_1 + range * sqrt(ln(2 |S||A| / delta) S_n / 2)  (docs/experiments.md),
// c_i = gamma * beta_i from the run itself, among the runs that satisfy the hypothesis
// 0 <= beta_i <= 1 (i < n). Each bound claims a rate of at most delta; the verdicts are
// exact binomial tests with Holm's correction across the rows (audit_verdicts.hpp).
#pragma once
#include "ttql/core/rational.hpp"

#include <cstdint>
#include <ostream>
#include <vector>

#include "ttql/core/rational.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/sim/run.hpp"

namespace ttql {

struct AuditConfig {
  std::size_t runs = 100;
  std::vector<std::uint64_t> ns;  // ascending, >= 1
  Rational delta{1, 20};
  Rational alpha{1, 20};         // Holm's family-wise level; 1 - confidence of the Clopper-Pearson intervals
  TargetRule rule = TargetRule::q_learning;
  StepSize step_size = StepSize::analysis;
  std::uint64_t seed = 1;         // run r uses run_seed(seed, r)
  Rational q0 = 0;               // Q_0(s, a) for every (s, a) ...
  bool q0_qstar = false;          // ... or Q_0 = the target's certified Q*, rounded to doubles
  unsigned precision = 128;       // of the MPFR evaluators
};

// One bound's test at one n: the runs (among hypothesis_holds) whose E_n exceeds it.
struct BoundTest {
  std::size_t violations = 0;  // certified E_n > rhs
  std::size_t undecided = 0;   // E_n and rhs enclosures overlap
  RatInterval rate;            // two-sided Clopper-Pearson interval (confidence 1 - alpha) of the violation rate
  RatInterval p_value;         // encloses [P(X >= violations + undecided), P(X >= violations)], X ~ Bin(runs, delta)
  std::string verdict;         // violated | undecided | not-refuted | supported | no-runs (audit_verdicts.hpp)
  double max_ratio = 0;        // max over runs of E_n / rhs (upper / lower bounds)
};

struct AuditRow {
  std::uint64_t n = 0;
  std::size_t hypothesis_holds = 0;      // runs certified to satisfy 0 <= beta_i <= 1 for i < n
  std::size_t hypothesis_undecided = 0;  // runs whose beta bounds straddle 0 or 1
  BoundTest printed;    // Theorem 1 as printed: alpha_n E_1 + sqrt(ln(1/delta) S_n / 2)
  BoundTest corrected;  // corrected: alpha_n E_1 + range sqrt(ln(2 |S||A| / delta) S_n / 2)
};

struct AuditResult {
  AuditConfig config;
  std::string pair_name, input_sha256;
  ErrorBounds delta{0, 0};  // MNE(Q_source) for the transfer rules
  std::uint64_t pairs = 0;  // |S||A| of the target
  Rational range = 0;       // gamma (r_max - r_min) / (1 - gamma): the range of gamma max_a Q*(s', a)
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

}  // namespace ttql
