// The rates results decided on concrete (gamma*beta, n): Theorems 1-3 and Corollary 1 on one
// sweep of alpha_n and S_n (each theorem's rows in its own module: thm1, thm2, thm3,
// corollary), and, for the callers, the grids, Lemma 2 and the documents of a series.
#pragma once
#include "ttql/core/rational.hpp"
#include "ttql/core/rational.hpp"

#include <cstdint>
#include <vector>

#include "ttql/rates/lemma2.hpp"
#include "ttql/rates/verdict_runs.hpp"
#include "ttql/rates/rate_grid.hpp"
#include "ttql/rates/rate_series.hpp"
#include "ttql/rates/rates.hpp"

namespace ttql {

// Largest c = gamma*beta* the rates results take: up to it, (n-1)^c, e^(2c) and the rows'
// scales stay inside MPFR's widest exponent range for every n the tool evaluates.
inline constexpr std::uint64_t kMaxRatesC = 1000000000000000;  // 10^15

struct RatesOptions {
  unsigned precision = 128;
  Rational delta{1, 20};  // Theorem 1's confidence parameter
  Rational e1{1};         // Theorem 1's E_1
  // The corrected Theorem 1 (docs/experiments.md): written only when pairs > 0, with
  // pairs = |S||A| and range = b - a = gamma (r_max - r_min) / (1 - gamma).
  std::uint64_t pairs = 0;
  Rational range = 0;
  // Exact rational alpha_n, S_n up to this n, when every c_i has at most kExactRatioBits bits
  // in numerator and denominator (their size grows with n and with c's).
  std::uint64_t exact_lhs_max_n = 8;
  // Consecutive n from about 3 * block_scale on are decided in blocks of n / block_scale
  // (rate_blocks.hpp); the tests shrink it to cross verdict changes inside blocks.
  std::uint64_t block_scale = 4096;
};
inline constexpr std::size_t kExactRatioBits = 128;

// Throws std::invalid_argument if some c_i exceeds kMaxRatesC or an n is out of reach (beyond
// the ratios given, or above kSweepMaxN without a constant c <= 1); cheap, so that a request
// of several series fails before the first is computed.
void check_rates_request(const DiscountedRatios& ratios, const std::vector<std::uint64_t>& ns);

// Decides every theorem and form for the ratios and the (ascending) n grid; check_rates_request first.
std::vector<RateSeries> decide_rates(const DiscountedRatios& ratios, const std::vector<std::uint64_t>& ns,
                                     const RatesOptions& options);

}  // namespace ttql
