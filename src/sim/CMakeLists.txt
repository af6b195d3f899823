# TTQL runs (Algorithms 1 and 2), sampling, the experiments and the Theorem 1 audit.
add_library(ttql_sim STATIC
  audit.cpp
  audit_verdicts.cpp
  bands.cpp
  experiment.cpp
  experiment_config.cpp
  run.cpp
  simulation.cpp
)
target_link_libraries(ttql_sim PUBLIC ttql_rates ttql_stats)
