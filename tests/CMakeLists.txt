find_package(Catch2 2.13 REQUIRED)

add_executable(ttql-tests
  test_main.cpp
  test_rational.cpp
  test_compact_rational.cpp
  test_huge_pages.cpp
  test_json_reader.cpp
  test_mdp_parse.cpp
  test_pair_reader.cpp
  test_sparse_generator.cpp
  test_interval.cpp
  test_rounding.cpp
  test_outward_probability_bounds.cpp
  test_outward_double.cpp
  test_solvers.cpp
  test_reference_vi.cpp
  test_reference_residual.cpp
  test_prop1.cpp
  test_distances.cpp
  test_coq_export.cpp
  test_coq_pair.cpp
  test_qstar_document.cpp
  test_enclosure_text.cpp
  test_runs.cpp
  test_audit_stats.cpp
  test_binomial_tail.cpp
  test_exact_cost.cpp
  test_runs_cli.cpp
  test_safe_rules.cpp
  test_bands.cpp
  test_cli.cpp
  test_rates.cpp
  test_rates_instances.cpp
  test_rates_cli.cpp
  test_messages.cpp
  test_errors.cpp
  test_output_safety.cpp
  test_output_rule.cpp
  test_prism_import.cpp
  test_ragged.cpp
  test_valid_input.cpp
  test_report_parts.cpp
  test_report_cli.cpp
  test_qstar_contract.cpp
  test_campaign.cpp
)
target_link_libraries(ttql-tests PRIVATE ttql ttql_dom_pair_oracle Catch2::Catch2)
target_compile_definitions(ttql-tests PRIVATE TTQL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(Catch)
# -w NoTests: a name CTest cut short (a ";" splits CMake lists) matches no case and must fail, not pass.
catch_discover_tests(ttql-tests EXTRA_ARGS -w NoTests)

# The committed certificates must be exactly what the current code writes.
add_test(NAME committed_certificates_regenerate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_certs.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR} --check $<TARGET_FILE:ttql-check>)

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

# Each layer of the producer includes only the layers below it; CLI11 only in app, Eigen only
# in solve; no source file over about 300 lines (docs/design.md, "Layers").
add_test(NAME layers_and_file_sizes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
# ... and that check can fail: each kind of violation injected into a copy makes it fail.
add_test(NAME layers_check_catches COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_catches.sh ${PROJECT_SOURCE_DIR})

# No false rejects: the producer's output under each of its options verifies.
add_test(NAME checker_accepts_every_option
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/false_reject.sh $<TARGET_FILE:ttql-certify> $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR})

# A valid pair beyond the checker's default input limits verifies under --max-input-mib.
add_test(NAME checker_large_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checker_large_input.sh $<TARGET_FILE:ttql-certify> $<TARGET_FILE:ttql-check> $<TARGET_FILE:ttql-gen-pair>)
set_tests_properties(checker_large_input PROPERTIES LABELS slow)

# The checker includes nothing from the producer, nor its JSON library (it reads JSON with RapidJSON).
add_test(NAME checker_is_independent
  COMMAND bash -c "! grep -rnE '#include [<\"](ttql/|\\.\\./|.*src/|nlohmann)' ${PROJECT_SOURCE_DIR}/checker/src")

target_compile_definitions(ttql-tests PRIVATE TTQL_CHECK_BINARY="$<TARGET_FILE:ttql-check>"
  TTQL_GEN_PAIR_BINARY="$<TARGET_FILE:ttql-gen-pair>"
  TTQL_CERTIFY_BINARY="$<TARGET_FILE:ttql-certify>")

# The must-reject corpus: one certificate per rule of the spec.
add_test(NAME checker_rejects_corpus
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_reject_corpus.sh $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR})

# At least 1000 seeded mutations of valid certificates, and 60 whole-file operations on their
# directories, each rejected by the checker.
add_executable(checker-mutation-tests test_checker_mutations.cpp test_checker_stats.cpp test_checker_reader.cpp
  test_checker_redecide_qstar.cpp test_checker_coverage.cpp test_checker_redecide_rates.cpp test_checker_rules.cpp
  test_checker_fast_residual.cpp)
target_link_libraries(checker-mutation-tests PRIVATE ttql_check_core Catch2::Catch2)
# The coverage tests run the two binaries (a smaller grid from the producer; the checker's printed line).
target_compile_definitions(checker-mutation-tests PRIVATE TTQL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TTQL_CERTIFY_BINARY="$<TARGET_FILE:ttql-certify>" TTQL_CHECK_BINARY="$<TARGET_FILE:ttql-check>")
add_dependencies(checker-mutation-tests ttql-certify ttql-check)
add_test(NAME checker_rejects_mutations COMMAND checker-mutation-tests -w NoTests "[values]")
add_test(NAME checker_rejects_file_operations COMMAND checker-mutation-tests -w NoTests "[files]")
add_test(NAME checker_holm_and_tails COMMAND checker-mutation-tests -w NoTests "[stats]")
add_test(NAME checker_streamed_reader COMMAND checker-mutation-tests -w NoTests "[reader]")
add_test(NAME checker_redecides_qstar COMMAND checker-mutation-tests -w NoTests "[qstar-redecide]")
# The Q* residual decided in 128-bit integers agrees with the exact one at the bound.
add_test(NAME checker_fast_residual COMMAND checker-mutation-tests -w NoTests "[fast-residual]")
# summary.json's counts_by_scope and coverage bound: what a run did not evaluate cannot be hidden (issue 26).
add_test(NAME checker_binds_coverage COMMAND checker-mutation-tests -w NoTests "[coverage]")
# A rates row's verdict as strong as the checker's own at each n; range rows start above 8.
add_test(NAME checker_redecides_rates COMMAND checker-mutation-tests -w NoTests "[rates-redecide]")
# Each rule's boundary: the cases that fail on a checker mutation no other fast test caught
# (docs/testing.md, "Checker mutations").
add_test(NAME checker_rule_boundaries COMMAND checker-mutation-tests -w NoTests "[rules]")

# Optional: a bounded libFuzzer run of the checker (cmake -DTTQL_FUZZ=ON; ctest -L fuzz).
option(TTQL_FUZZ "register the libFuzzer run of ttql-check (label fuzz; needs clang)" OFF)
if(TTQL_FUZZ)
  add_test(NAME checker_fuzz COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz-checker.sh 60)
  set_tests_properties(checker_fuzz PROPERTIES LABELS fuzz TIMEOUT 900)
endif()

# The Coq library builds and coqchk finds no axiom outside its allowlist in any of its .vo; every
# committed run directory of certs/ (the 50x50 pair included) regenerates byte for byte from its
# examples/*.json and certificates, and each script compiles and passes coqchk (docs/coq.md).
add_test(NAME coq_proofs_and_certificates
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-coq.sh --tool $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR}/certs)
# The script check accepts tests/coq/accept/ (shape checks that fail on an extra column) and
# rejects each cheat of tests/coq/reject/ (a Hypothesis, a Section Variable, an imported axiom, ...).
add_test(NAME coq_script_check_rejects_cheats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_scripts.sh ${PROJECT_SOURCE_DIR})
# proofs/Paper.v defines exactly the theorems of issue 12, each on allowlisted axioms only.
add_test(NAME coq_paper_names COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_paper_names.sh ${PROJECT_SOURCE_DIR})
# The data of each generated pair.v are those of its examples/*.json, read by an independent
# Python reader: the small examples, and one 50x50 pair whose target shares the source's P.
add_test(NAME coq_pair_data_matches_json
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_pair_data.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR}
    hand-pair omega-counterexample entrywise-counterexample small10x5)
add_test(NAME coq_pair_data_matches_json_50x50
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_pair_data.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR} paper50-r)
# Issue 27's attacks on a generated pair.v (a module inclusion, an unscanned keyword, a glued or
# non-ASCII name, a stdlib axiom, notation shadowing, a looser literal, data unlike the JSON):
# regeneration rejects each, coqchk alone those resting on an assumption; printed output passes.
add_test(NAME coq_attacks_rejected
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_attacks.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR})
# Editing a number in a generated script makes coqc fail.
add_test(NAME coq_scripts_fail_when_edited
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coq_mutations.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR})
set_tests_properties(coq_proofs_and_certificates coq_scripts_fail_when_edited coq_script_check_rejects_cheats
  coq_attacks_rejected coq_paper_names coq_pair_data_matches_json coq_pair_data_matches_json_50x50 PROPERTIES LABELS "coq;slow" TIMEOUT 1200)
# Three 50x50 developments: about 5 min of CPU, more on a loaded machine.
set_tests_properties(coq_proofs_and_certificates PROPERTIES TIMEOUT 2400)

# The everyday suite is `ctest -LE slow` (under 3 minutes); .ci/run runs everything. The reject
# corpus (13 s) and the seeded mutations (about 10 s) are in it: a weakened checker rule fails fast.
set_tests_properties(committed_certificates_regenerate PROPERTIES LABELS slow)

# The Python module python/ttql_pair, run by Debian's Python, the one that has Debian's numpy
# (python3 on PATH may be a pyenv build without it). -B: no __pycache__ in the source tree.
set(TTQL_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with Debian's python3-numpy, for the python/ tests")
add_test(NAME python_ttql_pair COMMAND ${TTQL_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/python/test_ttql_pair.py)
set_tests_properties(python_ttql_pair PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;TTQL_CERTIFY=$<TARGET_FILE:ttql-certify>")
# `pip install ./python` into a fresh venv, offline (12-20 s: a venv and pip).
add_test(NAME python_pip_install COMMAND ${TTQL_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pip_install.py)
set_tests_properties(python_pip_install PROPERTIES LABELS slow)

# The tests run these binaries.
add_dependencies(ttql-tests ttql-gen-pair ttql-check)

# The standing fuzz campaign on valid input: 200 seeded random pairs through the default
# command, each under a memory and time bound, exit 0 or 3 and verified (docs/testing.md).
add_executable(ttql-fuzz-pair fuzz_valid_pair.cpp)
add_test(NAME fuzz_valid_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_valid_input.sh $<TARGET_FILE:ttql-fuzz-pair>
          $<TARGET_FILE:ttql-certify> $<TARGET_FILE:ttql-check> 1 200 2)
set_tests_properties(fuzz_valid_input PROPERTIES LABELS slow TIMEOUT 3600)
# `cmake --install` gives a package others can find_package(ttql) and build on (tests/consumer/).
# It compiles a small project: 9 s on the shared 2-core machine, so not labelled slow.
add_test(NAME installed_library_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(installed_library_consumer PROPERTIES TIMEOUT 600)

# The reviewer's report in headless Chromium (tests/report_browser.sh): renders, no console
# message, table and plots visible, and its PDF (--out report.pdf). Five browser loads and three
# small runs: slow.
add_test(NAME report_in_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser.sh $<TARGET_FILE:ttql-certify> ${PROJECT_SOURCE_DIR})
set_tests_properties(report_in_browser PROPERTIES LABELS slow TIMEOUT 600)

add_test(NAME bench_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_bad_input.sh $<TARGET_FILE:bench-input> $<TARGET_FILE:bench-reference>)

# Campaigns (docs/campaign.md): bytes for any workers, shards merged, resume, kill, the summary.
add_test(NAME campaign_bytes_resume_shards
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign.sh $<TARGET_FILE:ttql-certify> $<TARGET_FILE:ttql-gen-pair>
          $<TARGET_FILE:ttql-check> ${PROJECT_SOURCE_DIR})
add_test(NAME campaign_paths
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_paths.sh $<TARGET_FILE:ttql-certify> $<TARGET_FILE:ttql-check>)
# Under mpirun -n 1, 2, 3: the same bytes; a killed rank and a resume (about 10 s). Skipped in
# the everyday suite where mpirun is absent; the full suite fails then (mpirun_present).
add_test(NAME campaign_mpi_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_mpi.sh $<TARGET_FILE:ttql-certify> ${TTQL_HAVE_MPI})
set_tests_properties(campaign_mpi_ranks PROPERTIES SKIP_RETURN_CODE 77 LABELS mpi)
add_test(NAME mpirun_present COMMAND bash -c "command -v mpirun >/dev/null || { echo 'mpirun not found: scripts/setup.sh installs openmpi-bin'; exit 1; }")
set_tests_properties(mpirun_present PROPERTIES LABELS "mpi;slow")
# Under a real single-node Slurm the test starts itself (munged, slurmctld, slurmd in a temp
# directory, on free ports): a job array of shards merged, srun -n 1, and srun --mpi=pmix -n 2
# give the bytes of a local run (about 20 s). Skipped where Slurm is absent or not root; the full
# suite fails then (slurm_present).
add_test(NAME campaign_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_slurm.sh $<TARGET_FILE:ttql-certify>
         $<TARGET_FILE:ttql-check> ${TTQL_HAVE_MPI})
set_tests_properties(campaign_slurm PROPERTIES SKIP_RETURN_CODE 77 LABELS "slurm;slow" TIMEOUT 300)
add_test(NAME slurm_present COMMAND bash -c "for p in munged slurmctld slurmd sbatch srun; do command -v $p >/dev/null || { echo \"$p not found: scripts/setup.sh installs slurm-wlm and munge\"; exit 1; }; done")
set_tests_properties(slurm_present PROPERTIES LABELS "slurm;slow")
