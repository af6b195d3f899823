#include "ttql/documents/audit_document.hpp"

#include <iomanip>
#include <sstream>

#include "ttql/core/rational.hpp"
#include "ttql/documents/certificate.hpp"
#include "ttql/rates/rate_grid.hpp"

namespace ttql {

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

namespace {

Json bound_test_json(const BoundTest& t) {
  return Json{{"violations", t.violations},
              {"undecided", t.undecided},
              {"rate", interval_json(t.rate)},
              {"p_value", interval_json(t.p_value)},
              {"verdict", t.verdict}};
}

}  // namespace

Json audit_certificate_json(const AuditResult& r, const std::string& input_path) {
  const AuditConfig& c = r.config;
  Json ns = Json::array(), rows = Json::array();
  for (auto n : c.ns) ns.push_back(n);
  for (const auto& row : r.rows)
    rows.push_back(Json{{"n", row.n},
                        {"hypothesis_holds", row.hypothesis_holds},
                        {"hypothesis_undecided", row.hypothesis_undecided},
                        {"printed", bound_test_json(row.printed)},
                        {"corrected", bound_test_json(row.corrected)}});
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
                    {"n", ns},
                    {"pairs", r.pairs},
                    {"range", to_rational_string(r.range)},
                    {"holm_family", kAuditHolmFamily}}},
              {"statement",
               "per n and bound: among runs with 0 <= beta_i <= 1 for all i < n, the rate of E_n > rhs is at most delta, "
               "for rhs = alpha_n E_1 + sqrt(ln(1/delta) S_n / 2) (printed, Theorem 1) and rhs = alpha_n E_1 + range "
               "sqrt(ln(2 pairs / delta) S_n / 2) (corrected); p_value encloses P(X >= k), X ~ Binomial(hypothesis_holds, "
               "delta), for k from violations + undecided to violations; verdict 'violated' iff Holm's step-down at level "
               "alpha rejects over holm_family, 'supported' iff not rejected and the Clopper-Pearson upper end for "
               "violations + undecided is at most delta, 'not-refuted' otherwise"},
              {"delta_mne_source", Json{{"lower", r.delta.lower}, {"upper", r.delta.upper}}},
              {"rows", rows},
              {"rerun", audit_rerun_command(c, input_path)}};
}

namespace {

std::string ucl_text(const BoundTest& t) {
  std::ostringstream o;
  o << std::setprecision(3) << t.rate.hi.convert_to<double>();
  return o.str();
}

// The p-value to 3 digits ("<1e-60" below the certificate's floor; a range if runs are undecided).
std::string short_p(const BoundTest& t) {
  std::ostringstream o;
  o << std::setprecision(3);
  if (t.p_value.lo == 0) o << "<1e-60";
  else if (t.p_value.hi / t.p_value.lo > Rational(1001, 1000)) o << t.p_value.lo.convert_to<double>() << ".." << t.p_value.hi.convert_to<double>();
  else o << t.p_value.hi.convert_to<double>();
  return o.str();
}

}  // namespace

std::string audit_table(const AuditResult& r) {
  std::ostringstream o;
  o << std::left << std::setw(9) << "n" << std::setw(10) << "hyp.holds";
  for (const char* b : {"printed: ", "corrected: "})
    o << std::setw(13) << (std::string(b) + "k") << std::setw(6) << "und." << std::setw(16) << "p-value" << std::setw(8)
      << "UCL" << std::setw(9) << "max E/rhs" << " " << std::setw(13) << "verdict";
  o << "\n";
  for (const auto& row : r.rows) {
    o << std::setw(9) << row.n << std::setw(10) << row.hypothesis_holds;
    for (const BoundTest* t : {&row.printed, &row.corrected}) {
      std::ostringstream ratio;
      ratio << std::setprecision(4) << t->max_ratio;
      o << std::setw(13) << t->violations << std::setw(6) << t->undecided << std::setw(16) << short_p(*t) << std::setw(8)
        << ucl_text(*t) << std::setw(9) << ratio.str() << " " << std::setw(13) << t->verdict;
    }
    o << "\n";
  }
  o << r.config.runs << " runs, rule " << audit_rule_name(r.config.rule) << ", delta = " << to_rational_string(r.config.delta)
    << ", seed " << r.config.seed << "; corrected: |S||A| = " << r.pairs << ", range = " << to_rational_string(r.range) << ", "
    << std::fixed << std::setprecision(1) << r.seconds << " s\n"
    << "k = violations among the hyp.holds runs; p-value = P(Bin(hyp.holds, delta) >= k); verdicts by Holm's step-down at level alpha = "
    << to_rational_string(r.config.alpha) << " over the rows of each bound; UCL = one-sided upper confidence limit "
    << "(confidence 1 - alpha/2) of the violation probability. 'not-refuted': no evidence against the bound, which is "
    << "not evidence for it; 'supported': UCL <= delta.\n";
  return o.str();
}

}  // namespace ttql
