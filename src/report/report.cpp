#include "ttql/report/report.hpp"

#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>

#include "ttql/paper/paper_results.hpp"
#include "ttql/core/rational.hpp"
#include "ttql/core/rounding.hpp"
#include "ttql/documents/rate_documents.hpp"
#include "ttql/rates/rates_endpoints.hpp"

namespace ttql {
namespace {

std::string params_text(const Json& params) {
  std::string out;
  for (const auto& [k, v] : params.items()) {
    if (!out.empty()) out += " ";
    out += k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  return out.empty() ? "-" : out;
}

std::string undecided_hint(const Certificate& in) {
  if (in.lhs.is_point() && in.rhs.is_point()) return "";
  const RatInterval& wide = in.lhs.is_point() ? in.rhs : in.lhs;
  return "enclosure radius " + display_upper_scientific((wide.hi - wide.lo) / 2) +
         " too wide for this comparison: rerun with --mode exact --witness exact";
}

// |hi - lo| <= 2^-(kPrintedBits - 4) max(|lo|, |hi|): an endpoint pair the rounding made.
bool narrow_as_printed(const RatInterval& x) {
  const Rational width = x.hi - x.lo, size = std::max(abs_q(x.lo), abs_q(x.hi));
  Rational bound = size;
  mpq_div_2exp(bound.backend().data(), size.backend().data(), kPrintedBits - 4);
  return width <= bound;
}

bool is_power_of_ten(std::uint64_t n, int& k) {
  for (k = 0; n % 10 == 0 && n > 1; ++k) n /= 10;
  return n == 1 && k >= 3;
}

// An undecided run: the rows more precision can decide, with the precision to rerun with, and
// those no precision decides (often both: the rows of n <= 8 and isolated n are single rows).
void print_undecided(std::ostream& out, const RateSeries& s, const VerdictRun& run, unsigned precision_bits,
                     const std::string& option) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> stuck, open;
  for (std::size_t j = run.first_row; j <= run.last_row; ++j)
    (undecided_at_any_precision(s.rows[j]) ? stuck : open).emplace_back(s.rows[j].n, s.rows[j].last);
  if (!open.empty())
    out << "      undecided at n = " << display_n_ranges(open) << ": enclosures at " << precision_bits
        << " bits overlap: rerun with " << option << " " << rates_precision_advice(s, open.back().second, precision_bits)
        << "\n";
  if (!stuck.empty())
    out << "      undecided at n = " << display_n_ranges(stuck) << ": the two sides agree to within the "
        << kPrintedBits << "-bit endpoints a certificate writes: no precision decides them\n";
}

}  // namespace

std::string display_interval(const RatInterval& x, int digits) {
  if (x.is_point()) {
    Rational r = round_to_decimal(x.lo, digits, Rounding::nearest);
    return (r == x.lo ? "" : "~") + to_decimal_string(r);
  }
  const RatInterval shown = outward_decimal(x, digits);
  return "[" + to_decimal_string(shown.lo) + ", " + to_decimal_string(shown.hi) + "]";
}

std::string display_upper_scientific(const Rational& x) { return scientific_ceiling(x); }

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

bool undecided_at_any_precision(const RateRow& row) {
  return row.verdict == Verdict::undecided && row.n == row.last && narrow_as_printed(row.lhs) && narrow_as_printed(row.rhs);
}

unsigned rates_precision_advice(const RateSeries& s, std::uint64_t last_n, unsigned precision_bits) {
  unsigned bits = 2 * precision_bits;
  std::string why;
  const auto c = s.ratio == "sequence" || s.ratio == "-" ? std::nullopt : parse_rational(s.ratio, why);
  if (c && *c > 0 && *c < 1) {
    const auto size = [](mpz_srcptr z) { return static_cast<long>(mpz_sizeinbase(z, 2)); };
    const long log_inverse_c = size(mpq_denref(c->backend().data())) - size(mpq_numref(c->backend().data())) + 1;
    long log_n = 0;
    while ((std::uint64_t{1} << log_n) < last_n && log_n < 63) ++log_n;
    const long needed = (log_inverse_c + log_n + 32 + 63) / 64 * 64;
    bits = std::max<unsigned>(bits, static_cast<unsigned>(std::min<long>(needed, 100000)));
  }
  return std::min(bits, 100000u);  // the options' upper bound
}

std::string display_n_points(const std::vector<std::uint64_t>& ns) { return display_n_ranges(consecutive_runs(ns)); }

void print_table(std::ostream& out, const std::vector<Certificate>& instances) {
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
                 unsigned precision_bits, const std::string& precision_option) {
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
      if (s.claims && run.verdict == Verdict::undecided) {
        print_undecided(out, s, run, precision_bits, precision_option);
        continue;
      }
      out << "      ";
      if (!s.claims) out << "values at n = " << display_n_ranges(run.ranges) << " (an enclosure, not a claim)";
      else out << verdict_name(run.verdict) << " at n = " << display_n_ranges(run.ranges);
      out << "\n";
    }
  }
}

}  // namespace ttql
