# One module per result of the paper: instances decided from certified quantities.
add_library(ttql_results STATIC
  binomial.cpp
  binomial_tail.cpp
  holm.cpp
  certificate.cpp
  corner_cube.cpp
  corollary.cpp
  delta.cpp
  lemma2.cpp
  paper_results.cpp
  pair_headline.cpp
  prop1.cpp
  prop1_chain.cpp
  prop1_instances.cpp
  prop1_step.cpp
  enclosure_text.cpp
  qstar_instances.cpp
  rate_blocks.cpp
  rate_closed_forms.cpp
  rate_documents.cpp
  rate_grid.cpp
  rate_point.cpp
  rate_ranges.cpp
  rates.cpp
  rates_endpoints.cpp
  rates_instances.cpp
  safe_condition.cpp
  thm1.cpp
  thm2.cpp
  thm3.cpp
)
target_link_libraries(ttql_results PUBLIC ttql_solve nlohmann_json::nlohmann_json)
