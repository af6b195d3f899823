// The prop1 result: Proposition 1 as printed, Delta <= its right-hand side, for every
// (gamma', gamma'', r', r'') in Omega and both readings of ||P1 - P2||: 32 instances.
#pragma once
#include <vector>

#include "ttql/results/instance.hpp"
#include "ttql/results/prop1.hpp"

namespace ttql {

// Every prop1 instance of the pair, with Delta enclosed by `delta`.
std::vector<Instance> prop1_instances(const MdpPair& pair, const PairDistances& distances, const RatInterval& delta);

}  // namespace ttql
