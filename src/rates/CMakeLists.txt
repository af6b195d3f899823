# The paper's pair-independent results: Theorem 1's right-hand side, Theorems 2 and 3, Corollary 1, Lemma 2, over alpha_n and S_n.
add_library(ttql_rates STATIC
  corollary.cpp
  lemma2.cpp
  rate_blocks.cpp
  rate_closed_forms.cpp
  rate_grid.cpp
  rate_point.cpp
  rate_ranges.cpp
  rates.cpp
  rates_endpoints.cpp
  rates_instances.cpp
  thm1.cpp
  thm2.cpp
  thm3.cpp
  verdict_runs.cpp
)
target_link_libraries(ttql_rates PUBLIC ttql_results)
