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

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// A = I - gamma P_pi and rhs = r_pi, written straight into A's arrays: P's rows are sorted by
// column, so a row of A is the policy's row of P with the diagonal merged in. A keeps its
// storage from one policy to the next; building it from triplets sorted and allocated about
// 0.4 GB afresh per policy at 10^6 states, a third of the time of policy iteration there.
void assemble_policy_system(const DoubleModel& d, const std::vector<std::size_t>& policy, RowMajorMatrix& A, Eigen::VectorXd& rhs) {
  const auto S = static_cast<Eigen::Index>(d.states);
  const int* p_start = d.P.outerIndexPtr();
  const int* p_next = d.P.innerIndexPtr();
  const double* p = d.P.valuePtr();
  auto policy_row = [&](Eigen::Index s) { return s * static_cast<Eigen::Index>(d.actions) + static_cast<Eigen::Index>(policy[static_cast<std::size_t>(s)]); };
  Eigen::Index stored = S;  // at most one entry per nonzero of P_pi, plus the diagonal
  for (Eigen::Index s = 0; s < S; ++s) stored += p_start[policy_row(s) + 1] - p_start[policy_row(s)];
  if (A.rows() != S || A.cols() != S) A.resize(S, S);
  A.resizeNonZeros(stored);
  int* a_start = A.outerIndexPtr();
  int* a_next = A.innerIndexPtr();
  double* a = A.valuePtr();
  int k = 0;
  for (Eigen::Index s = 0; s < S; ++s) {
    const Eigen::Index row = policy_row(s);
    rhs[s] = d.reward[row];
    a_start[s] = k;
    int diagonal = -1;
    double diagonal_value = 1.0;
    for (int j = p_start[row]; j < p_start[row + 1]; ++j) {
      if (p_next[j] == s) {
        diagonal_value += -d.gamma * p[j];
        continue;
      }
      if (diagonal < 0 && p_next[j] > s) a_next[diagonal = k++] = static_cast<int>(s);
      a_next[k] = p_next[j];
      a[k++] = -d.gamma * p[j];
    }
    if (diagonal < 0) a_next[diagonal = k++] = static_cast<int>(s);
    a[diagonal] = diagonal_value;
  }
  a_start[S] = k;
  A.resizeNonZeros(k);
}

// Solves A v = rhs: sparse LU for small S, else BiCGSTAB from `guess`.
Eigen::VectorXd solve_policy_system(const RowMajorMatrix& A, const Eigen::VectorXd& rhs, const Eigen::VectorXd& guess) {
  if (A.rows() <= 4000) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(Eigen::SparseMatrix<double>(A));  // SparseLU wants column-major storage
    if (lu.info() != Eigen::Success) throw std::runtime_error("policy evaluation: sparse LU failed");
    return lu.solve(rhs);
  }
  Eigen::BiCGSTAB<RowMajorMatrix, Eigen::DiagonalPreconditioner<double>> solver;
  solver.setTolerance(1e-15);
  solver.setMaxIterations(10000);
  solver.compute(A);
  return solver.solveWithGuess(rhs, guess);
}

}  // namespace

DoubleSolution policy_iteration_double(const DoubleModel& d, int max_iterations) {
  DoubleSolution sol;
  sol.policy.assign(d.states, 0);
  Eigen::VectorXd q = d.reward;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.states));
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(d.states));
  RowMajorMatrix A;
  for (std::size_t s = 0; s < d.states; ++s) {
    Eigen::Index best = 0;
    q.segment(static_cast<Eigen::Index>(s * d.actions), static_cast<Eigen::Index>(d.actions)).maxCoeff(&best);
    sol.policy[s] = static_cast<std::size_t>(best);
  }
  for (sol.iterations = 1; sol.iterations <= max_iterations; ++sol.iterations) {
    assemble_policy_system(d, sol.policy, A, rhs);
    v = solve_policy_system(A, rhs, v);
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
