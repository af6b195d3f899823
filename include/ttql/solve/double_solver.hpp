// Plain double-precision policy iteration: the fast proposer whose answer the certified
// layers then verify. Nothing it returns is trusted as a bound.
#pragma once
#include <Eigen/Sparse>
#include <cstddef>
#include <vector>

#include "ttql/mdp/mdp.hpp"
#include "ttql/solve/residual.hpp"

namespace ttql {

// The MDP rounded to nearest doubles, rewards times 2^-reward_scale: P as a (S*A) x S
// row-major sparse matrix. gamma is below 1 even where the exact gamma's nearest double
// is 1 (then it is the largest double below 1): the proposer only needs some gamma < 1.
struct DoubleModel {
  std::size_t states = 0, actions = 0;
  double gamma = 0;
  Eigen::VectorXd reward;                            // size S*A
  Eigen::SparseMatrix<double, Eigen::RowMajor> P;    // (S*A) x S
};
DoubleModel to_double_model(const Mdp& m, long reward_scale = 0);
// The same from an outward-rounded model, taking the upper bounds (gamma's lower one when
// its upper one is 1): any values near the exact data serve the proposer, and this avoids
// a second pass over the rationals.
DoubleModel to_double_model(const OutwardModel& o);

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
