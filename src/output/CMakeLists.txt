# Output directories and single files: the output rule (docs/design.md).
add_library(ttql_output STATIC
  output_dir.cpp
  output_file.cpp
  output_guard.cpp
  output_manifest.cpp
  output_staging.cpp
)
target_link_libraries(ttql_output PUBLIC ttql_documents)
