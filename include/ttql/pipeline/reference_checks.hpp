// The MPFR value-iteration reference of the pair's own two MDPs, compared with their certified Q*.
#pragma once
#include <ostream>
#include <vector>

#include "ttql/pipeline/certify_options.hpp"
#include "ttql/results/certificate.hpp"
#include "ttql/results/corner_cube.hpp"

namespace ttql {

// Runs the reference on the cube's source and target (one per core) where the iterations its
// stopping rule needs fit options.vi_budget; each check not made is appended to `skipped` with
// the reason. Returns, per cube.distinct, the qstar certificate's "reference" (null where none
// was run). Throws ConsistencyError when the reference disagrees with a certified Q*.
std::vector<Json> reference_checks(const CornerCube& cube, const CertifyOptions& options, Json& skipped,
                                   std::ostream* progress);

}  // namespace ttql
