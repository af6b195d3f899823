#include "ttql/results/pair_headline.hpp"

#include <algorithm>

#include "ttql/results/paper_results.hpp"
#include "ttql/results/rate_documents.hpp"
#include "ttql/results/rate_grid.hpp"

namespace ttql {
namespace {

// "ALL HOLD (69 instances)", or "VIOLATED Proposition 1 at 12 of 32 instances, ... (557 hold,
// 12 violated, 3 undecided)".
std::string pair_part(const std::vector<Instance>& instances) {
  const std::vector<ResultTally> tallies = tally_results(instances, {});
  const ResultTally all = total_tally(tallies);
  if (all.total() == 0) return "no instances";
  if (!all.violated && !all.undecided) return "ALL HOLD (" + std::to_string(all.total()) + " instances)";
  std::string out;
  using Field = std::size_t ResultTally::*;
  for (const Field field : {Field{&ResultTally::violated}, Field{&ResultTally::undecided}}) {
    std::string listed;
    for (const auto& t : tallies)
      if (t.*field)
        listed += (listed.empty() ? "" : ", ") + t.result + " at " + std::to_string(t.*field) + " of " +
                  std::to_string(t.total()) + " instances";
    if (!listed.empty()) out += (out.empty() ? "" : "; ") + std::string(field == &ResultTally::violated ? "VIOLATED " : "UNDECIDED ") + listed;
  }
  return out + " (" + std::to_string(all.holds) + " hold, " + std::to_string(all.violated) + " violated, " +
         std::to_string(all.undecided) + " undecided)";
}

// The paper's results at one c: what fails and where, what is undecided, or ALL HOLD.
std::string paper_part(const std::vector<const RateSeries*>& series) {
  std::string violated, undecided;
  std::uint64_t points = 0;
  for (const RateSeries* s : series) {
    if (!s->claims) continue;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> bad, open;
    for (const VerdictRun& run : merge_runs(*s)) {
      points += run.points;
      if (run.verdict == Verdict::violated) bad.insert(bad.end(), run.ranges.begin(), run.ranges.end());
      if (run.verdict == Verdict::undecided) open.insert(open.end(), run.ranges.begin(), run.ranges.end());
    }
    const std::string name = paper_result_name(s->theorem, s->form);
    if (!bad.empty()) violated += (violated.empty() ? "" : ", ") + name + " at n = " + format_n_ranges(bad);
    if (!open.empty()) undecided += (undecided.empty() ? "" : ", ") + name + " at n = " + format_n_ranges(open);
  }
  if (violated.empty() && undecided.empty()) return "ALL HOLD (" + std::to_string(points) + " instances)";
  return (violated.empty() ? "" : "VIOLATED " + violated) + (violated.empty() || undecided.empty() ? "" : "; ") +
         (undecided.empty() ? "" : "UNDECIDED " + undecided);
}

}  // namespace

std::string pair_verdict_line(const std::vector<Instance>& instances, const std::vector<RateSeries>& rates,
                              bool rates_evaluated) {
  std::string line = "verdict: pair: " + pair_part(instances);
  if (!rates_evaluated) return line + "; paper: rates not evaluated (--no-rates)";
  std::vector<std::string> ratios;  // in first-seen order
  for (const auto& s : rates)
    if (std::find(ratios.begin(), ratios.end(), s.ratio) == ratios.end()) ratios.push_back(s.ratio);
  for (const auto& c : ratios) {
    std::vector<const RateSeries*> at_c;
    for (const auto& s : rates)
      if (s.ratio == c) at_c.push_back(&s);
    line += "; paper, c = " + c + ": " + paper_part(at_c);
  }
  return line;
}

bool violated_in_scope(FailScope scope, const std::vector<Instance>& instances, const std::vector<RateSeries>& rates) {
  const ResultTally all = total_tally(tally_results(instances, scope == FailScope::all ? rates : std::vector<RateSeries>{}));
  return all.violated > 0;
}

}  // namespace ttql
