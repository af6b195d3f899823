// The prop1.step result: for each edge of the cube (two corners differing in one component),
// ||Q*(from) - Q*(to)||_inf <= the one-component bound the proof cites (Csaji 2008).
#pragma once
#include <vector>

#include "ttql/results/instance.hpp"
#include "ttql/results/corner_cube.hpp"

namespace ttql {

// Precondition: every cert of the cube is filled.
std::vector<Instance> prop1_step_instances(const MdpPair& pair, const PairDistances& distances, const CornerCube& cube);

}  // namespace ttql
