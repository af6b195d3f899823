// The delta result: Delta(M1, M2) = ||Q1* - Q2*||_inf, enclosed from the two certified Q*.
#pragma once
#include <cstddef>

#include "ttql/results/corner_cube.hpp"
#include "ttql/results/instance.hpp"

namespace ttql {

// An enclosure of ||Q*_a - Q*_b||_inf and the index s*A + a where its upper end is attained.
struct SupDistance {
  RatInterval value;
  std::size_t argmax = 0;
};
SupDistance sup_distance(const CubeMdp& a, const CubeMdp& b);  // exactly 0 when &a == &b

// The delta instance of the cube's source and target, and Delta itself.
Instance delta_instance(const CornerCube& cube, const SupDistance& delta);

}  // namespace ttql
