// The documents of a pair run: one certificate per instance and per rates series, and
// summary.json, all built from the plain results of results/ and rates/.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "ttql/documents/certificate.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/rates/rate_series.hpp"
#include "ttql/results/instance.hpp"
#include "ttql/results/skipped_check.hpp"

namespace ttql {

// The warning every command that decides Theorem 1 on this pair gives when a reward lies
// outside [0, 1], the paper's standing assumption; "" when every reward is inside. With
// `source_used` false only the target's rewards count (a Q-learning audit never reads the source).
std::string unit_reward_warning(const MdpPair& pair, bool source_used = true);

// What summary.json says about the run besides its results.
struct PairRun {
  std::string input_sha256;
  bool rates = true;        // the rates results were asked for, on the grid rates_n
  std::string rates_n;
  unsigned rates_precision = 128;
  std::vector<SkippedCheck> skipped;  // the checks not made
};

struct PairDocuments {
  std::vector<Certificate> certificates;                   // one per instance, in its order
  std::vector<std::pair<std::string, std::string>> files;  // their texts, then the rates certificates
  Json summary;                                            // summary.json (not in `files`)
  std::vector<std::string> warnings;                       // paper assumptions that fail for the pair
};

// The documents of `instances` and `rates` (in that order) for `pair`.
PairDocuments pair_documents(const MdpPair& pair, const std::vector<Instance>& instances, const std::vector<PairRates>& rates,
                             const PairRun& run);

}  // namespace ttql
