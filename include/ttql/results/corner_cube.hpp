// The cube of Proposition 1's proof: the 8 MDPs (P_i, r_j, gamma_k) built from a pair, and the
// distinct ones among them, each certified once and shared by every corner equal to it.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "ttql/mdp/mdp.hpp"
#include "ttql/results/instance.hpp"
#include "ttql/results/prop1.hpp"
#include "ttql/solve/qstar.hpp"

namespace ttql {

// All 8 corners, source-first in each component: (P1,r1,g1), (P1,r1,g2), ..., (P2,r2,g2).
extern const std::array<Corner, 8> kCorners;
inline constexpr Corner kSourceCorner{Side::source, Side::source, Side::source};
inline constexpr Corner kTargetCorner{Side::target, Side::target, Side::target};

struct CubeMdp {
  Mdp mdp;
  std::vector<Corner> corners;  // every corner whose MDP equals this one, in kCorners order
  QStarCertificate cert;        // filled by the caller (certify_qstar)
};

struct CornerCube {
  std::vector<CubeMdp> distinct;
  std::array<std::size_t, 8> of_corner{};  // kCorners[k] is distinct[of_corner[k]]
  std::size_t source = 0, target = 0;      // the pair's own MDPs (equal when source = target)
  std::size_t index_of(Corner c) const;
  CubeMdpRef ref(std::size_t j) const { return {j == source, j == target, distinct[j].corners[0]}; }
};

// The distinct MDPs of the pair's cube; certs left empty.
CornerCube build_corner_cube(const MdpPair& pair);

}  // namespace ttql
