// The human-readable output on stdout: the pair's instances, the rates series and the
// hints for undecided rows. The verdict line is paper_results.hpp's.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "ttql/results/certificate.hpp"
#include "ttql/results/rates_instances.hpp"

namespace ttql {

// An enclosure shown with `digits` significant digits, rounded outward so that the text
// still encloses the value: "0.1" for a point that is exactly 1/10, "[0.3333, 0.3334]".
std::string display_interval(const RatInterval& x, int digits = 6);

// x > 0 in scientific notation with two significant digits, rounded up: "1.1e-13".
std::string display_upper_scientific(const Rational& x);

// The evaluated points, for a reader: "1, 2", "3..100, 10^3, 10^4 (100 points)".
std::string display_n_points(const std::vector<std::uint64_t>& ns);
// The same for ascending, disjoint ranges [first, last] of n (a range row's n).
std::string display_n_ranges(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& ranges);

// One row per instance (theorem, parameters, lhs, rhs, verdict); an undecided row says why
// and what to rerun with.
void print_table(std::ostream& out, const std::vector<Instance>& instances);

// A rates series as the pair job or `rates` shows it: its paper name, c and origin, and
// the points of each verdict. `note` (may be empty) marks a paper assumption that fails.
struct RatesLine {
  const RateSeries* series;
  std::string origin;  // e.g. "beta* = 1"; may be empty
  std::string note;
};
void print_rates(std::ostream& out, const std::string& title, const std::vector<RatesLine>& lines,
                 unsigned precision_bits);

}  // namespace ttql
