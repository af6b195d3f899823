# Q* solvers: the untrusted double proposer, exact policy iteration, the residual enclosure, the reference value iteration (doubles, then MPFR).
add_library(ttql_solve STATIC
  double_solver.cpp
  exact_cost.cpp
  exact_solver.cpp
  qstar.cpp
  reference_residual.cpp
  residual.cpp
  value_iteration.cpp
  value_iteration_sweeps.cpp
)
target_link_libraries(ttql_solve PUBLIC ttql_mdp Eigen3::Eigen PRIVATE ${FLINT_LIB})
# FLINT's exact linear solvers (exact_solver.cpp) are this layer's alone.
target_include_directories(ttql_solve PRIVATE ${FLINT_INCLUDE_DIR})
