# The paper's names for the results and their tallies.
add_library(ttql_paper STATIC
  paper_results.cpp
)
target_link_libraries(ttql_paper PUBLIC ttql_rates)
