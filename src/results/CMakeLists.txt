# One module per result of the paper: instances decided from certified quantities.
add_library(ttql_results STATIC
  binomial.cpp
  certificate.cpp
  paper_results.cpp
  prop1.cpp
  rates.cpp
  rates_endpoints.cpp
  rates_instances.cpp
  safe_condition.cpp
)
target_link_libraries(ttql_results PUBLIC ttql_solve nlohmann_json::nlohmann_json)
