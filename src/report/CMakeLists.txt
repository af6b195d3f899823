# The reviewer's report: its model, HTML and Markdown rendering, SVG plots, and the checker run it shows.
add_library(ttql_report STATIC
  checker_run.cpp
  paper_index.cpp
  report.cpp
  report_explain.cpp
  report_fields.cpp
  report_input.cpp
  report_model.cpp
  report_pair.cpp
  report_plots.cpp
  report_render.cpp
  report_text.cpp
  pdf_print.cpp
  subprocess.cpp
  svg_plot.cpp
)
target_link_libraries(ttql_report PUBLIC ttql_output ttql_paper)
