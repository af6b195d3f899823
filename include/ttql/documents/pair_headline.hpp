// The main job's verdict line, with the pair apart from the paper (issue 26): the pair's own
// instances decide what the pair shows; the rates results depend only on c = gamma*beta*, so
// they are findings about the paper, told per c. A run that skipped the rates says so instead
// of letting "ALL HOLD" stand for them.
#pragma once
#include <string>
#include <vector>

#include "ttql/core/json.hpp"
#include "ttql/results/instance.hpp"
#include "ttql/rates/rate_grid.hpp"
#include "ttql/rates/rate_series.hpp"

namespace ttql {

// summary.json's `skipped` check for a beta* origin whose c is beyond the rates certificates.
inline constexpr const char* kSkippedRates = "rates results for beta* ";

// Which findings --fail-on-violation fails on: the pair's instances, or everything.
enum class FailScope { pair, all };

// e.g. "verdict: pair: ALL HOLD (69 instances); paper, c = 3/5: VIOLATED Theorem 3 (middle form)
// at n = 1..2; paper, c = 261/2500: ..."; without rates "...; paper: rates not evaluated
// (--no-rates)"; on a grid without some default n "...; paper: rates on n = 1..10 only; ...";
// and a beta* whose c is beyond the rates certificates is named as not evaluated. `rates` are
// the decided series; `summary` the run's summary.json (its rates_n_evaluated and skipped).
std::string pair_verdict_line(const std::vector<Instance>& instances, const std::vector<RateSeries>& rates,
                              const Json& summary);

// The n of the default grid (kDefaultRatesN) that `grid` lacks, in the grid grammar ("" if none).
std::string default_n_outside(const std::string& grid);

// summary.json's `coverage` of a pair run, {"evaluated": [...], "not_evaluated": [...]}: texts
// derived from its instances, rates_n_evaluated, rates and skipped only, by the rule of
// docs/certificate-spec.md ("summary.json"), which the checker re-derives.
Json summary_coverage(const Json& summary);
// "covers: A; B; not evaluated: C; D" (the checker prints the same line).
std::string coverage_line(const Json& coverage);

// Whether some finding in `scope` is violated (the pair's instances; with `all`, the rates rows too).
bool violated_in_scope(FailScope scope, const std::vector<Instance>& instances, const std::vector<RateSeries>& rates);

}  // namespace ttql
