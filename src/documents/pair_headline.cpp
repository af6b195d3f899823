#include "ttql/documents/pair_headline.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "ttql/paper/paper_results.hpp"
#include "ttql/rates/verdict_runs.hpp"
#include "ttql/rates/rate_grid.hpp"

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
                              const Json& summary) {
  std::string line = "verdict: pair: " + pair_part(instances);
  if (!summary.contains("rates_n_evaluated")) return line + "; paper: rates not evaluated (--no-rates)";
  // A smaller grid first: a paper ALL HOLD below is on these n only.
  const std::string grid = summary.at("rates_n_evaluated").get<std::string>();
  if (!default_n_outside(grid).empty()) line += "; paper: rates on n = " + grid + " only";
  std::vector<std::string> ratios;  // in first-seen order
  for (const auto& s : rates)
    if (std::find(ratios.begin(), ratios.end(), s.ratio) == ratios.end()) ratios.push_back(s.ratio);
  for (const auto& c : ratios) {
    std::vector<const RateSeries*> at_c;
    for (const auto& s : rates)
      if (s.ratio == c) at_c.push_back(&s);
    line += "; paper, c = " + c + ": " + paper_part(at_c);
  }
  for (const auto& s : summary.value("skipped", Json::array()))
    if (const std::string check = s.at("check"); check.starts_with(kSkippedRates))
      line += "; paper, beta* " + check.substr(std::string_view(kSkippedRates).size()) + ": not evaluated (c above 10^15)";
  return line;
}

std::string default_n_outside(const std::string& grid) {
  const std::vector<std::uint64_t> have = parse_n_range(grid);
  std::vector<std::uint64_t> out;
  for (std::uint64_t n : parse_n_range(kDefaultRatesN))
    if (!std::binary_search(have.begin(), have.end(), n)) out.push_back(n);
  return format_n_grid(out);
}

Json summary_coverage(const Json& summary) {
  std::map<std::string, std::size_t> rows;  // instances by theorem
  for (const auto& r : summary.at("instances")) ++rows[r.at("theorem").get<std::string>()];
  Json evaluated = Json::array({"Q* of the 8 corners' distinct MDPs (" + std::to_string(rows["qstar"]) +
                                "), Delta, Proposition 1 (" + std::to_string(rows["prop1"]) + "), chains (" +
                                std::to_string(rows["prop1.chain"]) + "), steps (" + std::to_string(rows["prop1.step"]) +
                                ")"});
  Json not_evaluated = Json::array();
  if (summary.contains("rates_n_evaluated")) {
    std::set<std::string> origins;  // "1" < "delta/mne(0)" < "given"
    for (const auto& r : summary.at("rates")) origins.insert(r.at("params").at("beta_star").get<std::string>());
    std::string listed;
    for (const auto& o : origins) listed += (listed.empty() ? "" : ", ") + o;
    const std::string grid = summary.at("rates_n_evaluated").get<std::string>();
    evaluated.push_back("rates for beta* " + listed + " on n = " + grid);
    if (const std::string outside = default_n_outside(grid); !outside.empty())
      not_evaluated.push_back("rates at n = " + outside + " of the default grid (--rates-n)");
  } else {
    not_evaluated.push_back("rates (--no-rates)");
  }
  std::set<std::string> skipped;  // in the order of their texts, whatever the file's
  for (const auto& s : summary.value("skipped", Json::array())) skipped.insert(s.at("check").get<std::string>());
  for (const auto& check : skipped)
    not_evaluated.push_back(check.starts_with(kSkippedRates)
                                ? "rates for beta* " + check.substr(std::string_view(kSkippedRates).size()) + ": c above 10^15"
                                : check + " (--vi-budget)");
  not_evaluated.push_back("Theorem 1 audit (ttql-certify audit)");  // a pair run gives Theorem 1's values only
  return Json{{"evaluated", evaluated}, {"not_evaluated", not_evaluated}};
}

std::string coverage_line(const Json& coverage) {
  std::string out = "covers: ";
  for (const char* key : {"evaluated", "not_evaluated"})
    for (std::size_t i = 0; i < coverage.at(key).size(); ++i)
      out += (i ? "; " : key[0] == 'n' ? "; not evaluated: " : "") + coverage.at(key)[i].get<std::string>();
  return out;
}

bool violated_in_scope(FailScope scope, const std::vector<Instance>& instances, const std::vector<RateSeries>& rates) {
  const ResultTally all = total_tally(tally_results(instances, scope == FailScope::all ? rates : std::vector<RateSeries>{}));
  return all.violated > 0;
}

}  // namespace ttql
