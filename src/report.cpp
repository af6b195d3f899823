#include "ttql/report.hpp"

#include <array>
#include <iomanip>
#include <sstream>

#include "ttql/rational.hpp"

namespace ttql {
namespace {

std::string display_bound(const mpq_class& x, int digits, Rounding direction) {
  return to_decimal_string(round_to_decimal(x, digits, direction));
}

std::string params_text(const Json& params) {
  std::string out;
  for (const auto& [k, v] : params.items()) {
    if (!out.empty()) out += " ";
    out += k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  return out.empty() ? "-" : out;
}

}  // namespace

std::string display_interval(const RatInterval& x, int digits) {
  if (x.is_point()) {
    mpq_class r = round_to_decimal(x.lo, digits, Rounding::nearest);
    return (r == x.lo ? "" : "~") + to_decimal_string(r);
  }
  return "[" + display_bound(x.lo, digits, Rounding::down) + ", " + display_bound(x.hi, digits, Rounding::up) + "]";
}

void print_table(std::ostream& out, const std::vector<Instance>& instances) {
  std::size_t w_theorem = 7, w_params = 6, w_lhs = 3, w_rhs = 3;
  std::vector<std::array<std::string, 5>> rows;
  int holds = 0, violated = 0, undecided = 0;
  for (const auto& in : instances) {
    rows.push_back({in.theorem, params_text(in.params), display_interval(in.lhs), display_interval(in.rhs),
                    verdict_name(in.verdict)});
    w_theorem = std::max(w_theorem, rows.back()[0].size());
    w_params = std::max(w_params, rows.back()[1].size());
    w_lhs = std::max(w_lhs, rows.back()[2].size());
    w_rhs = std::max(w_rhs, rows.back()[3].size());
    (in.verdict == Verdict::holds ? holds : in.verdict == Verdict::violated ? violated : undecided)++;
  }
  auto line = [&](const std::array<std::string, 5>& r) {
    out << std::left << std::setw(static_cast<int>(w_theorem)) << r[0] << "  " << std::setw(static_cast<int>(w_params))
        << r[1] << "  " << std::setw(static_cast<int>(w_lhs)) << r[2] << "  " << std::setw(static_cast<int>(w_rhs))
        << r[3] << "  " << r[4] << "\n";
  };
  line({"theorem", "params", "lhs", "rhs", "verdict"});
  for (const auto& r : rows) line(r);
  out << instances.size() << " instances: " << holds << " hold, " << violated << " violated, " << undecided
      << " undecided\n";
}

void print_rate_runs(std::ostream& out, const std::vector<std::string>& labels,
                     const std::vector<std::vector<VerdictRun>>& runs) {
  if (labels.empty()) return;
  out << "\nrates (gamma = the target's gamma; n runs by verdict):\n";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    out << "  " << std::left << std::setw(44) << labels[i];
    for (const auto& r : runs[i])
      out << " " << verdict_name(r.verdict) << ":" << r.first << (r.first == r.last ? "" : ".." + std::to_string(r.last));
    out << "\n";
  }
}

}  // namespace ttql
