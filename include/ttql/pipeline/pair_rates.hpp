// The rates results of a pair: Theorems 1-3 and Corollary 1 at c = gamma_target * beta* for
// beta* = 1, Delta / MNE(Q_0 = 0) (rounded up) and the --beta values.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "ttql/pipeline/certify_options.hpp"
#include "ttql/results/corner_cube.hpp"
#include "ttql/rates/rates_instances.hpp"
#include "ttql/results/skipped_check.hpp"

namespace ttql {

// Decides the series of every distinct c (each beta* origin once); a c above kMaxRatesC is
// not decided but appended to `skipped` with the reason. `target` is the pair's target MDP,
// certified; `delta` encloses Delta.
std::vector<PairRates> decide_pair_rates(const MdpPair& pair, const CubeMdp& target, const RatInterval& delta,
                                         const CertifyOptions& options, std::vector<SkippedCheck>& skipped, std::ostream* progress);

}  // namespace ttql
