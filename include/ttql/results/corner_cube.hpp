// The cube of Proposition 1's proof: the 8 MDPs (P_i, r_j, gamma_k) built from a pair, and the
// distinct ones among them, each certified once and shared by every corner equal to it.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "ttql/mdp/mdp.hpp"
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
  std::string file;             // its qstar certificate: qstar-source.json, qstar-target.json or qstar-P1-r2-g1.json
};

struct CornerCube {
  std::vector<CubeMdp> distinct;
  std::array<std::size_t, 8> of_corner{};  // kCorners[k] is distinct[of_corner[k]]
  std::size_t source = 0, target = 0;      // the pair's own MDPs (equal when source = target)
  std::size_t index_of(Corner c) const;
};

// The distinct MDPs of the pair's cube, with their certificate file names; certs left empty.
CornerCube build_corner_cube(const MdpPair& pair);

// "P1,r2,g1" -> "P1-r2-g1": a corner or order label as a file name part.
std::string file_token(const std::string& label);

}  // namespace ttql
