// Instances of Theorems 1-3, the harmonic-sum lemma and the Corollary's constants,
// decided on concrete (gamma*beta, n), and their sweep certificates.
#pragma once
#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ttql/results/certificate.hpp"
#include "ttql/results/rates.hpp"

namespace ttql {

// An enclosure of value * 2^-scale (scale 0: of the value itself), within the endpoint bound.
struct ScaledInterval {
  RatInterval value;
  std::uint64_t scale = 0;
};

struct RateRow {
  std::uint64_t n = 0;
  RatInterval lhs, rhs;  // enclosures of the two sides times 2^-scale (rates_endpoints.hpp)
  Verdict verdict = Verdict::undecided;
  std::vector<std::pair<const char*, ScaledInterval>> terms;  // enclosures of the factors, informational
  std::uint64_t scale = 0;
};

// One theorem, one printed form, one ratio (constant c or a sequence): rows for every n
// in the formula's domain.
struct RateSeries {
  std::string theorem;  // thm3, thm2, thm1, corollary
  std::string form;     // thm3: middle|final; thm2: printed|intermediate; thm1: rhs; corollary: constant
  std::string ratio;    // gamma_beta as "P/Q", or "sequence"
  std::string statement, definitions;
  std::vector<RateRow> rows;
  std::vector<std::uint64_t> outside_domain;  // n where the printed formula is undefined (a real power of n-2 < 0)
  std::vector<std::pair<std::uint64_t, std::uint64_t>> lemma_pairs;  // lemma2: (a, b) of rows 2j, 2j+1
  Json extra_params = Json::object();  // thm1: e1 and delta
  // false for a series of values (Theorem 1's right-hand side): its rows are enclosures, not
  // claims, get the verdict "value" and are not counted as holding.
  bool claims = true;
};

// Largest c = gamma*beta* the rates results take: up to it, (n-1)^c, e^(2c) and the rows'
// scales stay inside MPFR's widest exponent range for every n the tool evaluates.
inline constexpr std::uint64_t kMaxRatesC = 1000000000000000;  // 10^15

struct RatesOptions {
  unsigned precision = 128;
  mpq_class delta{1, 20};  // Theorem 1's confidence parameter
  mpq_class e1{1};         // Theorem 1's E_1
  // Exact rational alpha_n, S_n up to this n, when every c_i has at most kExactRatioBits bits
  // in numerator and denominator (their size grows with n and with c's).
  std::uint64_t exact_lhs_max_n = 8;
};
inline constexpr std::size_t kExactRatioBits = 128;

// Decides every theorem and form for the ratios and the (ascending) n grid. Throws
// std::invalid_argument if some c_i exceeds kMaxRatesC or n is out of reach.
std::vector<RateSeries> decide_rates(const DiscountedRatios& ratios, const std::vector<std::uint64_t>& ns,
                                     const RatesOptions& options);

// The harmonic-sum lemma for (a, b): two series rows, the hypothesis a < b and the
// conclusion sum_{i=a}^{b} 1/i <= 1/a + ln b - ln a, decided separately.
RateSeries decide_lemma2(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& ab, unsigned precision);

// Parses "1..100", "7", "logspace:a..b:k" (k values, geometric, rounded to integers)
// and comma lists of these into an ascending, duplicate-free list of n >= 1.
// Throws std::invalid_argument with a reason.
std::vector<std::uint64_t> parse_n_range(const std::string& text);

// A comma list of exact rationals >= 0 ("1/2,0.45"). Throws std::invalid_argument naming
// `option` and the offending item.
std::vector<mpq_class> parse_nonnegative_rationals(const std::string& text, const std::string& option);

// The maximal runs [first, last] of consecutive integers in `ns` (ascending).
std::vector<std::pair<std::uint64_t, std::uint64_t>> consecutive_runs(const std::vector<std::uint64_t>& ns);

// The grid `ns` (ascending) in the grammar parse_n_range reads: "1..100,1000,10000" (runs
// of three or more as a..b).
std::string format_n_grid(const std::vector<std::uint64_t>& ns);

// Maximal runs of consecutive grid points with the same verdict (one run for a series of
// values), with the points each run evaluated.
struct VerdictRun {
  std::uint64_t first, last;
  Verdict verdict;
  std::vector<std::uint64_t> points;
};
std::vector<VerdictRun> merge_runs(const RateSeries& s);
// "holds", "violated", "undecided", or "value" for a series that makes no claim.
const char* row_verdict_name(const RateSeries& s, Verdict v);

// The certificate document of a series, and its rows for summary.json (merged runs).
// "thm3-middle-c9_20.json": theorem, form and ratio, filesystem-safe.
std::string rate_file_name(const RateSeries& s);
// with_terms: each row also lists its factors' enclosures (informational; a checker
// recomputes them), for sweeps of at most 10^4 rows.
Json rate_certificate_json(const RateSeries& s, unsigned precision, const std::string& file, bool with_terms = true);
// Summary rows: one per merged run, its "n" the run's points in the --n grammar.
Json rate_summary_rows(const RateSeries& s, const std::string& file);

}  // namespace ttql
