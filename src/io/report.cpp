#include "ttql/io/report.hpp"

#include <array>
#include <iomanip>
#include <sstream>

#include "ttql/results/paper_results.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/rounding.hpp"

namespace ttql {
namespace {

std::string display_bound(const Rational& x, int digits, Rounding direction) {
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

std::string undecided_hint(const Instance& in) {
  if (in.lhs.is_point() && in.rhs.is_point()) return "";
  const RatInterval& wide = in.lhs.is_point() ? in.rhs : in.lhs;
  return "enclosure radius " + display_upper_scientific((wide.hi - wide.lo) / 2) +
         " too wide for this comparison: rerun with --mode exact --witness exact";
}

bool is_power_of_ten(std::uint64_t n, int& k) {
  for (k = 0; n % 10 == 0 && n > 1; ++k) n /= 10;
  return n == 1 && k >= 3;
}

}  // namespace

std::string display_interval(const RatInterval& x, int digits) {
  if (x.is_point()) {
    Rational r = round_to_decimal(x.lo, digits, Rounding::nearest);
    return (r == x.lo ? "" : "~") + to_decimal_string(r);
  }
  return "[" + display_bound(x.lo, digits, Rounding::down) + ", " + display_bound(x.hi, digits, Rounding::up) + "]";
}

std::string display_upper_scientific(const Rational& x) { return scientific_up(x); }

std::string display_n_ranges(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& ranges) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> joined;
  std::uint64_t points = 0;
  for (const auto& r : ranges) {
    points += r.second - r.first + 1;
    if (!joined.empty() && joined.back().second + 1 == r.first) joined.back().second = r.second;
    else joined.push_back(r);
  }
  std::string out;
  auto point = [](std::uint64_t n) {
    int k = 0;
    return is_power_of_ten(n, k) ? "10^" + std::to_string(k) : std::to_string(n);
  };
  for (const auto& [first, last] : joined) {
    if (last >= first + 2) out += (out.empty() ? "" : ", ") + std::to_string(first) + ".." + std::to_string(last);
    else
      for (std::uint64_t v = first; v <= last; ++v) out += (out.empty() ? "" : ", ") + point(v);
  }
  if (points > 1) out += " (" + std::to_string(points) + " points)";
  return out;
}

std::string display_n_points(const std::vector<std::uint64_t>& ns) { return display_n_ranges(consecutive_runs(ns)); }

void print_table(std::ostream& out, const std::vector<Instance>& instances) {
  std::size_t w_theorem = 7, w_params = 6, w_lhs = 3, w_rhs = 3;
  std::vector<std::array<std::string, 6>> rows;
  for (const auto& in : instances) {
    rows.push_back({in.theorem, params_text(in.params), display_interval(in.lhs), display_interval(in.rhs),
                    verdict_name(in.verdict), in.verdict == Verdict::undecided ? undecided_hint(in) : ""});
    w_theorem = std::max(w_theorem, rows.back()[0].size());
    w_params = std::max(w_params, rows.back()[1].size());
    w_lhs = std::max(w_lhs, rows.back()[2].size());
    w_rhs = std::max(w_rhs, rows.back()[3].size());
  }
  auto line = [&](const std::array<std::string, 6>& r) {
    out << std::left << std::setw(static_cast<int>(w_theorem)) << r[0] << "  " << std::setw(static_cast<int>(w_params))
        << r[1] << "  " << std::setw(static_cast<int>(w_lhs)) << r[2] << "  " << std::setw(static_cast<int>(w_rhs))
        << r[3] << "  " << r[4] << (r[5].empty() ? "" : ": " + r[5]) << "\n";
  };
  line({"theorem", "params", "lhs", "rhs", "verdict", ""});
  for (const auto& r : rows) line(r);
}

void print_rates(std::ostream& out, const std::string& title, const std::vector<RatesLine>& lines,
                 unsigned precision_bits) {
  if (lines.empty()) return;
  out << "\n" << title << "\n";
  for (const auto& l : lines) {
    const RateSeries& s = *l.series;
    std::string label = paper_result_name(s.theorem, s.form) + " [" + s.theorem + " " + s.form + "]";
    if (s.ratio != "-") label += ", c = " + s.ratio;
    if (!l.origin.empty()) label += " (" + l.origin + ")";
    out << "  " << label << (l.note.empty() ? "" : " *" + l.note) << ":\n";
    if (s.theorem == "lemma2") {  // rows 2j, 2j+1: hypothesis and conclusion of pair j
      for (const auto& r : s.rows) {
        const auto& [a, b] = s.lemma_pairs.at(r.n / 2);
        out << "      (a, b) = (" << a << ", " << b << ") " << (r.n % 2 ? "conclusion" : "hypothesis a < b") << ": "
            << verdict_name(r.verdict) << "\n";
      }
      continue;
    }
    for (const auto& run : merge_runs(s)) {
      out << "      ";
      if (!s.claims) out << "values at n = " << display_n_ranges(run.ranges) << " (an enclosure, not a claim)";
      else out << verdict_name(run.verdict) << " at n = " << display_n_ranges(run.ranges);
      if (s.claims && run.verdict == Verdict::undecided)
        out << ": enclosures at " << precision_bits << " bits overlap: rerun with a higher precision ("
            << 2 * precision_bits << " bits)";
      out << "\n";
    }
  }
}

}  // namespace ttql
