// Plain double-precision policy iteration: the fast proposer whose answer the certified
// layers then verify. Nothing it returns is trusted as a bound.
#pragma once
#include <Eigen/Sparse>
#include <cstddef>
#include <vector>

#include "ttql/mdp/mdp.hpp"
#include "ttql/solve/double_model.hpp"

namespace ttql {

// The MDP rounded to nearest doubles, rewards times 2^-reward_scale. gamma is below 1 even
// where the exact gamma's nearest double is 1 (then it is the largest double below 1): the
// proposer only needs some gamma < 1. (Enclosure mode proposes from OutwardModel::upper.)
DoubleModel to_double_model(const Mdp& m, long reward_scale = 0);

struct DoubleSolution {
  std::vector<std::size_t> policy;  // size S
  Eigen::VectorXd q;                // size S*A, approximately Q*
  int iterations = 0;
};

// Howard policy iteration from the greedy policy of r. Policy evaluation uses a sparse LU
// factorisation for small state counts and preconditioned BiCGSTAB for large ones. Stops
// when no action improves on the current one by more than a relative 1e-13, or after
// max_iterations. Postcondition: policy is greedy for q up to that tolerance. Throws
// std::runtime_error if a factorisation fails; q may hold non-finite values on overflow.
DoubleSolution policy_iteration_double(const DoubleModel& model, int max_iterations = 200);

}  // namespace ttql
