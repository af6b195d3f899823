# Coq export: each pair's pair.v, the rates scripts, and their regeneration for check-coq.sh.
add_library(ttql_coq STATIC
  coq_export.cpp
  coq_pair.cpp
  coq_pair_text.cpp
  coq_regenerate.cpp
)
target_link_libraries(ttql_coq PUBLIC ttql_documents)
