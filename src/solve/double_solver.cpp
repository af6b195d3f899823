#include "ttql/solve/double_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ttql/core/rounding.hpp"

namespace ttql {

namespace {
constexpr double kLargestBelowOne = 1.0 - 0x1p-53;
}  // namespace

DoubleModel to_double_model(const Mdp& m, long reward_scale) {
  DoubleModel d;
  d.states = m.states;
  d.actions = m.actions;
  d.gamma = std::min(to_double_nearest(m.gamma), kLargestBelowOne);
  d.reward.resize(static_cast<Eigen::Index>(m.pairs()));
  // Rows are sorted by next state, so the row-major matrix is filled in order.
  d.P.resize(static_cast<Eigen::Index>(m.pairs()), static_cast<Eigen::Index>(m.states));
  d.P.reserve(static_cast<Eigen::Index>(m.nonzeros()));
  for (std::size_t i = 0; i < m.pairs(); ++i) {
    d.reward[static_cast<Eigen::Index>(i)] = to_double_nearest(m.reward[i], reward_scale);
    d.P.startVec(static_cast<Eigen::Index>(i));
    for (const auto& t : m.rows[i])
      d.P.insertBack(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(t.next)) = to_double_nearest(t.probability);
  }
  d.P.finalize();
  return d;
}

namespace {

// Solves (I - gamma P_pi) v = r_pi.
Eigen::VectorXd evaluate_policy(const DoubleModel& d, const std::vector<std::size_t>& policy, const Eigen::VectorXd& guess) {
  const auto S = static_cast<Eigen::Index>(d.states);
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs(S);
  for (Eigen::Index s = 0; s < S; ++s) {
    const Eigen::Index row = s * static_cast<Eigen::Index>(d.actions) + static_cast<Eigen::Index>(policy[static_cast<std::size_t>(s)]);
    rhs[s] = d.reward[row];
    triplets.emplace_back(s, s, 1.0);
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(d.P, row); it; ++it)
      triplets.emplace_back(s, it.col(), -d.gamma * it.value());
  }
  Eigen::SparseMatrix<double> A(S, S);
  A.setFromTriplets(triplets.begin(), triplets.end());
  if (S <= 4000) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) throw std::runtime_error("policy evaluation: sparse LU failed");
    return lu.solve(rhs);
  }
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::DiagonalPreconditioner<double>> solver;
  solver.setTolerance(1e-15);
  solver.setMaxIterations(10000);
  solver.compute(A);
  Eigen::VectorXd v = solver.solveWithGuess(rhs, guess);
  return v;
}

}  // namespace

DoubleSolution policy_iteration_double(const DoubleModel& d, int max_iterations) {
  DoubleSolution sol;
  sol.policy.assign(d.states, 0);
  Eigen::VectorXd q = d.reward;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.states));
  for (std::size_t s = 0; s < d.states; ++s) {
    Eigen::Index best = 0;
    q.segment(static_cast<Eigen::Index>(s * d.actions), static_cast<Eigen::Index>(d.actions)).maxCoeff(&best);
    sol.policy[s] = static_cast<std::size_t>(best);
  }
  for (sol.iterations = 1; sol.iterations <= max_iterations; ++sol.iterations) {
    v = evaluate_policy(d, sol.policy, v);
    q = d.reward + d.gamma * (d.P * v);
    bool changed = false;
    for (std::size_t s = 0; s < d.states; ++s) {
      const Eigen::Index base = static_cast<Eigen::Index>(s * d.actions);
      Eigen::Index best = 0;
      double best_value = q.segment(base, static_cast<Eigen::Index>(d.actions)).maxCoeff(&best);
      double current = q[base + static_cast<Eigen::Index>(sol.policy[s])];
      if (best_value > current + 1e-13 * (1.0 + std::abs(current))) {
        sol.policy[s] = static_cast<std::size_t>(best);
        changed = true;
      }
    }
    if (!changed) break;
  }
  sol.q = q;
  return sol;
}

}  // namespace ttql
