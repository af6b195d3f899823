# The command lines (CLI11).
add_library(ttql_app STATIC
  cli.cpp
  import_cli.cpp
  rates_cli.cpp
  report_cli.cpp
  runs_cli.cpp
)
target_link_libraries(ttql_app PUBLIC ttql_pipeline CLI11::CLI11)
