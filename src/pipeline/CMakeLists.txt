# The main job: certify_pair, orchestration only, and the steps it runs that are not a result.
add_library(ttql_pipeline STATIC
  certify_pair.cpp
  pair_rates.cpp
  reference_checks.cpp
)
target_link_libraries(ttql_pipeline PUBLIC ttql_coq ttql_paper ttql_figures ttql_output)
