// A rates series as documents: its certificate, its summary rows and its file name.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ttql/core/json.hpp"
#include "ttql/rates/rate_series.hpp"
#include "ttql/rates/verdict_runs.hpp"

namespace ttql {

// "holds", "violated", "undecided", or "value" for a series that makes no claim.
const char* row_verdict_name(const RateSeries& s, Verdict v);

// The certificate document of a series, and its rows for summary.json (merged runs).
// "thm3-middle-c9_20.json": theorem, form and ratio, filesystem-safe.
std::string rate_file_name(const RateSeries& s);
// with_terms: each row also lists its factors' enclosures (informational; a checker
// recomputes them), for sweeps of at most 10^4 rows.
Json rate_certificate_json(const RateSeries& s, unsigned precision, const std::string& file, bool with_terms = true);
// Summary rows: one per merged run, its "n" the run's points in the --n grammar.
// The certificate's rows are single n or range rows (n_from..n_to); params.n is the grid.
Json rate_summary_rows(const RateSeries& s, const std::string& file);

// summary.json of a `ttql-certify rates` run over the series `all`: counts, each series' smallest
// violating n, and the summary rows of every series.
Json rates_summary_json(const std::vector<RateSeries>& all, unsigned precision);

}  // namespace ttql
