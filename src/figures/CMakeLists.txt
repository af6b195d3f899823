# An experiment run's CSVs, tables and figures.
add_library(ttql_figures STATIC
  experiment_figures.cpp
  experiment_output.cpp
)
target_link_libraries(ttql_figures PUBLIC ttql_documents)
