// The paper's own numbering for the tool's instance ids, and verdict tallies per result:
// what the headline, summary.json's counts and the exit status are computed from.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ttql/results/instance.hpp"
#include "ttql/rates/rates_instances.hpp"

namespace ttql {

// "Proposition 1", "Theorem 3 (middle form)", "Theorem 2's proof, bound (sumw2)", ...
// `form` is a rates series' form ("" for the pair instances).
std::string paper_result_name(const std::string& theorem, const std::string& form = "");

struct ResultTally {
  std::string result;  // paper_result_name
  std::size_t holds = 0, violated = 0, undecided = 0;
  std::size_t total() const { return holds + violated + undecided; }
};

// One tally per paper result, in first-seen order: the pair's instances, then every row of
// every rates series that makes a claim (a Theorem 1 right-hand side is a value, not a claim,
// and is not counted).
std::vector<ResultTally> tally_results(const std::vector<Instance>& instances, const std::vector<RateSeries>& rates);

// The sum over all tallies.
ResultTally total_tally(const std::vector<ResultTally>& tallies);

// The one line that ends stdout, e.g.
//   "verdict: VIOLATED: Theorem 3 (middle form) at 2 of 105 instances; 649 of 651 instances hold, 0 undecided"
std::string verdict_line(const std::vector<ResultTally>& tallies);

}  // namespace ttql
