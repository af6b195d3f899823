# Certificates, reports, Coq export, figures and output directories.
add_library(ttql_io STATIC
  coq_export.cpp
  coq_pair.cpp
  coq_pair_text.cpp
  coq_regenerate.cpp
  experiment_figures.cpp
  experiment_output.cpp
  output_dir.cpp
  output_file.cpp
  output_guard.cpp
  output_manifest.cpp
  output_staging.cpp
  report.cpp
  report_text.cpp
  svg_plot.cpp
  paper_index.cpp
  report_input.cpp
  checker_run.cpp
  report_explain.cpp
  report_fields.cpp
  report_model.cpp
  report_pair.cpp
  report_plots.cpp
  report_render.cpp
)
target_link_libraries(ttql_io PUBLIC ttql_sim)
