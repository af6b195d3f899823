// The prop1.chain result: Delta <= the sum of the proof's three one-component bounds along
// each of the 6 orders of changing r, P and gamma, for both norms: 12 instances.
#pragma once
#include <vector>

#include "ttql/results/instance.hpp"
#include "ttql/results/prop1.hpp"

namespace ttql {

std::vector<Instance> prop1_chain_instances(const MdpPair& pair, const PairDistances& distances, const RatInterval& delta);

}  // namespace ttql
