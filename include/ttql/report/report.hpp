// The human-readable output on stdout: the pair's instances, the rates series and the
// hints for undecided rows. The verdict line is paper_results.hpp's.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "ttql/documents/certificate.hpp"
#include "ttql/rates/rates_instances.hpp"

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
void print_table(std::ostream& out, const std::vector<Certificate>& instances);

// A rates series as the pair job or `rates` shows it: its paper name, c and origin, and
// the points of each verdict. `note` (may be empty) marks a paper assumption that fails.
// Undecided points say what decides them: `precision_option` with the bits rates_precision_advice
// gives, or, for a single-n row whose sides agree to within its written endpoints, that no
// precision does.
struct RatesLine {
  const RateSeries* series;
  std::string origin;  // e.g. "beta* = 1"; may be empty
  std::string note;
};
void print_rates(std::ostream& out, const std::string& title, const std::vector<RatesLine>& lines,
                 unsigned precision_bits, const std::string& precision_option = "--precision");

// The precision to advise for a series' undecided range rows up to n = last_n at
// precision_bits: twice as many, and for a constant 0 < c < 1 at least log2(1/c) + log2(n) +
// 32 bits (a multiple of 64): the bounds of Theorems 2 and 3 and the Corollary are equalities
// at c = 0, so their sides differ by about c, and a sweep of n steps loses about log2(n) bits.
unsigned rates_precision_advice(const RateSeries& s, std::uint64_t last_n, unsigned precision_bits);

// Whether an undecided single-n row is undecided whatever the precision: its written sides
// are as narrow as the certificates' kPrintedBits-bit endpoints allow (results/rates_endpoints.hpp),
// so the sides agree to within that resolution. A range row's verdict comes from the full
// enclosures, never from the written hull: false.
bool undecided_at_any_precision(const RateRow& row);

}  // namespace ttql
