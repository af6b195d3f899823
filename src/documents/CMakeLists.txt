# Every certificate and summary document, built from the plain results of the layers below:
# the pair's certificates and summary.json, the rates certificates and summary, the Theorem 1
# audit's certificate and an experiment's results.json.
add_library(ttql_documents STATIC
  audit_document.cpp
  certificate.cpp
  enclosure_text.cpp
  experiment_document.cpp
  pair_certificates.cpp
  pair_documents.cpp
  pair_headline.cpp
  qstar_document.cpp
  rate_documents.cpp
)
target_link_libraries(ttql_documents PUBLIC ttql_sim ttql_paper)
