// The main job's verdict line, with the pair apart from the paper (issue 26): the pair's own
// instances decide what the pair shows; the rates results depend only on c = gamma*beta*, so
// they are findings about the paper, told per c. A run that skipped the rates says so instead
// of letting "ALL HOLD" stand for them.
#pragma once
#include <string>
#include <vector>

#include "ttql/results/certificate.hpp"
#include "ttql/results/rate_series.hpp"

namespace ttql {

// Which findings --fail-on-violation fails on: the pair's instances, or everything.
enum class FailScope { pair, all };

// e.g. "verdict: pair: ALL HOLD (69 instances); paper, c = 3/5: VIOLATED Theorem 3 (middle form)
// at n = 1..2; paper, c = 261/2500: ..." and, without rates, "...; paper: rates not evaluated".
// `rates` are the decided series; `rates_evaluated` false for --no-rates.
std::string pair_verdict_line(const std::vector<Instance>& instances, const std::vector<RateSeries>& rates,
                              bool rates_evaluated);

// Whether some finding in `scope` is violated (the pair's instances; with `all`, the rates rows too).
bool violated_in_scope(FailScope scope, const std::vector<Instance>& instances, const std::vector<RateSeries>& rates);

}  // namespace ttql
