# Pair results: Q*, Delta, Proposition 1 and its proof, the safe condition; each turns certified quantities into decided instances (plain values; their documents are documents/).
add_library(ttql_results STATIC
  corner_cube.cpp
  delta.cpp
  prop1.cpp
  prop1_chain.cpp
  prop1_instances.cpp
  prop1_step.cpp
  qstar_instances.cpp
  safe_condition.cpp
)
target_link_libraries(ttql_results PUBLIC ttql_solve)
