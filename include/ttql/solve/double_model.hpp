// An MDP in doubles for the proposer: what plain policy iteration reads.
#pragma once
#include <Eigen/Sparse>
#include <cstddef>

namespace ttql {

// P as a (S*A) x S row-major sparse matrix, rewards and gamma < 1 as doubles. Nothing here is
// a bound by itself: to_double_model rounds to nearest, to_outward_model keeps upper bounds.
struct DoubleModel {
  std::size_t states = 0, actions = 0;
  double gamma = 0;
  Eigen::VectorXd reward;                            // size S*A
  Eigen::SparseMatrix<double, Eigen::RowMajor> P;    // (S*A) x S
};

}  // namespace ttql
