# The command lines (CLI11).
add_library(ttql_app STATIC
  campaign_command.cpp
  certify_command.cpp
  cli.cpp
  coq_command.cpp
  import_command.cpp
  output_options.cpp
  rates_command.cpp
  report_command.cpp
  run_commands.cpp
)
target_link_libraries(ttql_app PUBLIC ttql_campaign ttql_pipeline ttql_report CLI11::CLI11)
