find_package(Catch2 2.13 REQUIRED)

add_executable(ttql-tests
  test_main.cpp
  test_rational.cpp
  test_json_reader.cpp
  test_mdp_parse.cpp
  test_interval.cpp
  test_rounding.cpp
  test_solvers.cpp
  test_prop1.cpp
  test_coq_export.cpp
  test_runs.cpp
  test_runs_cli.cpp
  test_cli.cpp
  test_rates.cpp
  test_rates_instances.cpp
  test_rates_cli.cpp
)
target_link_libraries(ttql-tests PRIVATE ttql_core Catch2::Catch2)
target_compile_definitions(ttql-tests PRIVATE TTQL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(Catch)
catch_discover_tests(ttql-tests)

# The committed certificates must be exactly what the current code writes.
add_test(NAME committed_certificates_regenerate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_certs.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR} --check)

# The generated example pairs must be what the seeded generator writes.
add_test(NAME generated_examples_regenerate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_examples.sh $<TARGET_FILE:ttql-gen-pair> ${PROJECT_SOURCE_DIR})

# Every committed certificate verifies with the independent checker (audits: all but their
# counts, which the slow test re-derives by re-simulating every run).
add_test(NAME committed_certificates_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_certs.sh $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR})
add_test(NAME committed_audits_rerun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_certs.sh $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR} --rerun)
set_tests_properties(committed_audits_rerun PROPERTIES LABELS slow TIMEOUT 1800)

# No false rejects: the producer's output under each of its options verifies.
add_test(NAME checker_accepts_every_option
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/false_reject.sh $<TARGET_FILE:ttql-certify> $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR})

# The checker includes nothing from the producer, nor its JSON library (it reads JSON with RapidJSON).
add_test(NAME checker_is_independent
  COMMAND bash -c "! grep -rnE '#include [<\"](ttql/|\\.\\./|.*src/|nlohmann)' ${PROJECT_SOURCE_DIR}/checker/src")

target_compile_definitions(ttql-tests PRIVATE TTQL_CHECK_BINARY="$<TARGET_FILE:ttql-check>")

# The must-reject corpus: one certificate per rule of the spec.
add_test(NAME checker_rejects_corpus
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_reject_corpus.sh $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR})

# At least 1000 seeded mutations of valid certificates, and 60 whole-file operations on their
# directories, each rejected by the checker.
add_executable(checker-mutation-tests test_checker_mutations.cpp)
target_link_libraries(checker-mutation-tests PRIVATE ttql_check_core Catch2::Catch2)
target_compile_definitions(checker-mutation-tests PRIVATE TTQL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME checker_rejects_mutations COMMAND checker-mutation-tests "[values]")
add_test(NAME checker_rejects_file_operations COMMAND checker-mutation-tests "[files]")

# Optional: a bounded libFuzzer run of the checker (cmake -DTTQL_FUZZ=ON; ctest -L fuzz).
option(TTQL_FUZZ "register the libFuzzer run of ttql-check (label fuzz; needs clang)" OFF)
if(TTQL_FUZZ)
  add_test(NAME checker_fuzz COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz-checker.sh 60)
  set_tests_properties(checker_fuzz PROPERTIES LABELS fuzz TIMEOUT 900)
endif()

# The Coq library builds with no Admitted and no axiom outside its allowlist, and every
# committed per-instance script (certs/**/*.v) compiles against it.
add_test(NAME coq_proofs_and_certificates COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-coq.sh ${PROJECT_SOURCE_DIR}/certs)
# Editing a number in a generated script makes coqc fail.
add_test(NAME coq_scripts_fail_when_edited
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_mutations.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR})
set_tests_properties(coq_proofs_and_certificates coq_scripts_fail_when_edited PROPERTIES LABELS coq TIMEOUT 1200)
