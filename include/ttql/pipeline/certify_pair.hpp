// The main job: certify Q* of an MDP pair and of the auxiliary MDPs of Proposition 1's
// proof, and decide every qstar, delta, prop1, prop1.chain and prop1.step instance.
#pragma once
#include <gmpxx.h>

#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ttql/results/certificate.hpp"
#include "ttql/core/errors.hpp"
#include "ttql/mdp/mdp.hpp"
#include "ttql/solve/qstar.hpp"
#include "ttql/results/rates_instances.hpp"

namespace ttql {

struct CertifyOptions {
  SolveMode mode = SolveMode::automatic;
  unsigned vi_precision = 113;           // bits of the MPFR reference value iteration
  mpq_class vi_width{1, 1000000};        // its certified enclosure width target
  // Its iteration budget: an MDP whose stopping rule needs more (value_iteration_iterations_needed)
  // is not compared, and summary.json says so under "skipped".
  std::uint64_t vi_budget = 100000;
  // Exact mode's witness: the exact Q* up to this many characters of text, else its
  // 20-digit rounding with an exact residual bound (0: always rounded).
  std::size_t exact_witness_max_chars = kExactWitnessMaxChars;
  // The rates results (Theorems 1-3, Corollary) with gamma = the target's gamma and
  // beta* in {1, Delta / MNE(Q_0 = 0)} plus these, on the grid `rates_n`.
  bool rates = true;
  std::vector<mpq_class> extra_betas;
  std::string rates_n = "1..100,1000,10000,100000,1000000";
  unsigned rates_precision = 128;
  // Also write a Coq proof script beside each certificate that has one (docs/coq.md).
  bool coq = false;
};

// A rates series decided for the pair, with the beta* it came from ("1", "delta/mne(0)", "given").
struct PairRates {
  RateSeries series;
  std::string beta_origin;
};

struct PairResult {
  std::vector<Instance> instances;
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
