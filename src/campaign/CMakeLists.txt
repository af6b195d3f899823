# Campaigns: families of pairs, each task one run of the main job, into one checkable directory.
add_library(ttql_campaign STATIC
  campaign_dir.cpp
  campaign_run.cpp
  campaign_spec.cpp
  campaign_summary.cpp
  campaign_task_run.cpp
)
target_link_libraries(ttql_campaign PUBLIC ttql_pipeline)
