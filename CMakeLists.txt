cmake_minimum_required(VERSION 3.25)
project(ttql_certify VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Directed rounding (src/rounding.cpp) is only honoured when the compiler may not
# assume round-to-nearest and may not fuse a*b+c into one FMA (DESIGN.md, traps).
add_compile_options(-frounding-math -ffp-contract=off -Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR 105329).
add_compile_options(-Wno-restrict)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
find_library(MPFR_LIB mpfr REQUIRED)

add_library(ttql_core STATIC
  src/rational.cpp
  src/simulation.cpp
  src/run.cpp
  src/runs_cli.cpp
  src/audit.cpp
  src/binomial.cpp
  src/experiment.cpp
  src/experiment_output.cpp
  src/safe_condition.cpp
  src/random_mdp.cpp
  src/coq_export.cpp
  src/json_reader.cpp
  src/mdp_parse.cpp
  src/rounding.cpp
  src/interval.cpp
  src/double_solver.cpp
  src/exact_solver.cpp
  src/residual.cpp
  src/value_iteration.cpp
  src/qstar.cpp
  src/prop1.cpp
  src/real_interval.cpp
  src/rates.cpp
  src/rates_instances.cpp
  src/rates_endpoints.cpp
  src/rates_cli.cpp
  src/certificate.cpp
  src/sha256.cpp
  src/atomic_output.cpp
  src/report.cpp
  src/certify_pair.cpp
  src/cli.cpp
)
target_include_directories(ttql_core PUBLIC include)
target_compile_definitions(ttql_core PUBLIC TTQL_VERSION="${PROJECT_VERSION}")
target_link_libraries(ttql_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  CLI11::CLI11 OpenSSL::Crypto PkgConfig::GMPXX ${MPFR_LIB})

add_executable(ttql-certify src/main.cpp)
target_link_libraries(ttql-certify PRIVATE ttql_core)

add_executable(ttql-gen-pair examples/generator/gen_pair.cpp)
target_link_libraries(ttql-gen-pair PRIVATE ttql_core)

add_executable(bench-solvers bench/bench_solvers.cpp)
target_link_libraries(bench-solvers PRIVATE ttql_core)

add_subdirectory(checker)

enable_testing()
add_subdirectory(tests)

add_executable(bench-rates bench/bench_rates.cpp)
target_link_libraries(bench-rates PRIVATE ttql_core)

# The Coq library proofs/ (not part of `all`: it needs coqc; CI builds it through the
# coq_proofs_and_certificates test). `cmake --build build --target proofs`.
add_custom_target(proofs
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-coq.sh --library-only
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Coq: building and checking proofs/")
