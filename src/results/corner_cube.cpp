#include "ttql/results/corner_cube.hpp"

namespace ttql {

const std::array<Corner, 8> kCorners = [] {
  std::array<Corner, 8> c{};
  int k = 0;
  for (Side p : {Side::source, Side::target})
    for (Side r : {Side::source, Side::target})
      for (Side g : {Side::source, Side::target}) c[k++] = Corner{p, r, g};
  return c;
}();

std::size_t CornerCube::index_of(Corner c) const {
  for (std::size_t k = 0; k < 8; ++k)
    if (kCorners[k] == c) return of_corner[k];
  return 0;  // unreachable: kCorners holds every corner
}

CornerCube build_corner_cube(const MdpPair& pair) {
  CornerCube cube;
  cube.distinct.reserve(8);
  for (std::size_t k = 0; k < 8; ++k) {
    Mdp m = make_corner(pair, kCorners[k]);
    std::size_t found = cube.distinct.size();
    for (std::size_t j = 0; j < cube.distinct.size(); ++j)
      if (cube.distinct[j].mdp == m) found = j;
    if (found == cube.distinct.size()) cube.distinct.push_back(CubeMdp{std::move(m), {}, {}});
    cube.distinct[found].corners.push_back(kCorners[k]);
    cube.of_corner[k] = found;
  }
  cube.source = cube.index_of(kSourceCorner);
  cube.target = cube.index_of(kTargetCorner);
  return cube;
}

}  // namespace ttql
