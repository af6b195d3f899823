# Campaigns: families of pairs, each task one run of the main job, into one checkable directory.
add_library(ttql_campaign STATIC
  campaign_dir.cpp
  campaign_engine.cpp
  campaign_report.cpp
  campaign_run.cpp
  campaign_spec.cpp
  campaign_summary.cpp
  campaign_task_run.cpp
)
target_link_libraries(ttql_campaign PUBLIC ttql_pipeline ttql_report)
# campaign_mpi.cpp is not part of this library: the top-level CMakeLists.txt compiles it into
# ttql-certify itself where Open MPI and Boost.MPI are found, so that the library (and its
# installed package) never needs MPI.
