// The qstar result: one instance per distinct MDP of the cube, stating the certified residual
// bound of its Q* witness (and so each Q*(s,a) enclosure).
#pragma once
#include <optional>
#include <string>

#include "ttql/results/corner_cube.hpp"
#include "ttql/results/instance.hpp"

namespace ttql {

// The instance of cube.distinct[j] as `role` ("source", "target" or "auxiliary": a pair whose
// source equals its target has one MDP in both roles, and two instances); `reference` is the
// reference value iteration that was compared with it, if one was run.
Instance qstar_instance(const CornerCube& cube, std::size_t j, const std::string& role,
                        const std::optional<ReferenceCheck>& reference);

}  // namespace ttql
