#include "ttql/rates/verdict_runs.hpp"

namespace ttql {

std::vector<VerdictRun> merge_runs(const RateSeries& s) {
  std::vector<VerdictRun> runs;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const RateRow& r = s.rows[i];
    const bool extends = !runs.empty() && s.theorem != "lemma2" && (!s.claims || runs.back().verdict == r.verdict);
    if (!extends) runs.push_back(VerdictRun{r.n, r.last, r.verdict, {}, 0, i, i});
    VerdictRun& run = runs.back();
    run.last = r.last;
    run.last_row = i;
    run.ranges.emplace_back(r.n, r.last);
    run.points += r.last - r.n + 1;
  }
  return runs;
}

}  // namespace ttql
