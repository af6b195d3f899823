// The reference value iteration of the pair's own two MDPs, compared with their certified Q*.
#pragma once
#include <ostream>
#include <vector>

#include "ttql/pipeline/certify_options.hpp"
#include "ttql/results/corner_cube.hpp"
#include "ttql/results/instance.hpp"
#include "ttql/results/skipped_check.hpp"
#include "ttql/solve/qstar.hpp"
#include "ttql/solve/value_iteration.hpp"

namespace ttql {

// Runs the reference on the cube's source and target (one per core) where the iterations its
// stopping rule needs fit options.vi_budget; each check not made is appended to `skipped` with
// the reason. Returns, per cube.distinct, the reference that agreed with it (none where none
// was run). Throws ConsistencyError when the reference disagrees with a certified Q*.
std::vector<std::optional<ReferenceCheck>> reference_checks(const CornerCube& cube, const CertifyOptions& options,
                                                           std::vector<SkippedCheck>& skipped,
                                   std::ostream* progress);

// Throws ConsistencyError (naming `role` and the first (s, a)) unless the reference's enclosure
// contains the exact Q* (exact mode) or meets the certified enclosure at every (s, a).
// Precondition: both are of one MDP with `actions` actions.
void check_reference_agrees(const ValueIterationResult& reference, const QStarCertificate& certified, std::size_t actions,
                            const std::string& role);

}  // namespace ttql
