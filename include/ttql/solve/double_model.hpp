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

  // Moves hand P over by swapping: Eigen 3.4's SparseMatrix has no move constructor, so the
  // defaulted moves would copy it (384 MB at 10^6 states, and half a second).
  DoubleModel() = default;
  DoubleModel(const DoubleModel&) = default;
  DoubleModel& operator=(const DoubleModel&) = default;
  DoubleModel(DoubleModel&& other) noexcept
      : states(other.states), actions(other.actions), gamma(other.gamma), reward(std::move(other.reward)) {
    P.swap(other.P);
  }
  DoubleModel& operator=(DoubleModel&& other) noexcept {
    states = other.states, actions = other.actions, gamma = other.gamma;
    reward = std::move(other.reward);
    P.swap(other.P);
    return *this;
  }
};

}  // namespace ttql
