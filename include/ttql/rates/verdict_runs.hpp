// A rates series' rows merged into maximal runs of one verdict: what the summary, the verdict
// line and the report each print one line for.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "ttql/rates/rate_series.hpp"

namespace ttql {

// Maximal runs of consecutive rows with the same verdict (one run for a series of values):
// the rows rows[first_row..last_row], covering the n ranges `ranges` (points n in all).
struct VerdictRun {
  std::uint64_t first, last;  // the run's smallest and largest n
  Verdict verdict;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  std::uint64_t points = 0;
  std::size_t first_row = 0, last_row = 0;
};
std::vector<VerdictRun> merge_runs(const RateSeries& s);

}  // namespace ttql
