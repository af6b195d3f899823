# Certificates, reports, Coq export, figures and output directories.
add_library(ttql_io STATIC
  coq_export.cpp
  coq_pair.cpp
  experiment_output.cpp
  output_dir.cpp
  report.cpp
)
target_link_libraries(ttql_io PUBLIC ttql_sim)
