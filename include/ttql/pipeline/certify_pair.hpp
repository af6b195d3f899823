// The main job: certify Q* of an MDP pair and of the auxiliary MDPs of Proposition 1's
// proof, and decide every qstar, delta, prop1, prop1.chain and prop1.step instance.
#pragma once
#include "ttql/core/rational.hpp"

#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ttql/core/errors.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/pipeline/certify_options.hpp"
#include "ttql/pipeline/pair_rates.hpp"
#include "ttql/documents/certificate.hpp"
#include "ttql/results/instance.hpp"

namespace ttql {

struct PairResult {
  std::vector<Instance> instances;        // the decisions, as results/ computes them
  std::vector<Certificate> certificates;  // their documents, one per instance in its order
  std::vector<PairRates> rates;
  std::vector<std::string> warnings;  // paper assumptions that fail for this pair, and what they affect
  Json summary;
  std::vector<std::pair<std::string, std::string>> files;  // name -> content, summary.json included
  std::vector<std::string> coq_notes;  // with options.coq: certificates or rows that got no Coq proof, and why
};

// Decides every instance of the pair. `progress`, if not null, receives one line per
// solved MDP. Throws ConsistencyError when the reference value iteration disagrees with
// the certified Q*. Postcondition: every verdict follows from the printed enclosures.
PairResult certify_pair(const MdpPair& pair, const std::string& input_sha256, const CertifyOptions& options,
                        std::ostream* progress);

}  // namespace ttql
