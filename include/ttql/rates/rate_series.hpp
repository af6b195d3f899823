// The rows and series every rates result (Theorems 1-3, Corollary 1, Lemma 2) is decided in.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ttql/core/interval.hpp"

namespace ttql {

// An enclosure of value * 2^-scale (scale 0: of the value itself), within the endpoint bound.
struct ScaledInterval {
  RatInterval value;
  std::uint64_t scale = 0;
};

// One n (last == n), or a range row: every n from n to last, with the hull of their sides
// and the verdict each of them has (docs/certificate-spec.md, "Range rows").
struct RateRow {
  std::uint64_t n = 0, last = 0;
  RatInterval lhs, rhs;  // enclosures of the two sides times 2^-scale (rates_endpoints.hpp)
  Verdict verdict = Verdict::undecided;
  std::vector<std::pair<const char*, ScaledInterval>> terms;  // enclosures of the factors, informational
  std::uint64_t scale = 0;
};

struct OpenRange;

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
  // Theorem 1's constants, which its certificates' params state: E_1 and delta; a sequence's
  // c_n; for the corrected form also |S||A| and the reward range it uses.
  struct Thm1Constants {
    Rational e1, delta;
    std::vector<Rational> c_sequence;
    std::uint64_t pairs = 0;  // 0: the printed form
    Rational range;
  };
  std::optional<Thm1Constants> thm1;  // thm1 series only
  // false for a series of values (Theorem 1's right-hand side): its rows are enclosures, not
  // claims, get the verdict "value" and are not counted as holding.
  bool claims = true;
  std::shared_ptr<OpenRange> open;  // the range row being collected (rate_ranges.hpp)
  // Block evaluation (rate_ranges.hpp): a block this series could not decide as a whole asks
  // for its n one by one (replay); while other series replay, this one ignores points (skip).
  bool replay = false, skip = false;
};

// A rates series decided for a pair, with the beta* it came from ("1", "delta/mne(0)", "given").
struct PairRates {
  RateSeries series;
  std::string beta_origin;
};

}  // namespace ttql
