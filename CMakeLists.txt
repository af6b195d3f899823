cmake_minimum_required(VERSION 3.25)
project(ttql_certify VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Directed rounding (src/core/rounding.cpp) is only honoured when the compiler may not
# assume round-to-nearest and may not fuse a*b+c into one FMA (docs/design.md, traps).
add_compile_options(-frounding-math -ffp-contract=off -Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR 105329).
add_compile_options(-Wno-restrict)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PkgConfig REQUIRED)
# GMP under Boost.Multiprecision's mpq_rational (the producer); gmpxx for the checker only.
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
find_library(MPFR_LIB mpfr REQUIRED)
# FLINT (Debian: libflint-dev, no pkg-config file) for exact policy evaluation.
find_path(FLINT_INCLUDE_DIR flint/fmpz_mat.h REQUIRED)
find_library(FLINT_LIB flint REQUIRED)
# A target rather than a path, so that the installed package config finds MPFR anew.
add_library(MPFR::MPFR UNKNOWN IMPORTED)
set_target_properties(MPFR::MPFR PROPERTIES IMPORTED_LOCATION ${MPFR_LIB})
# MPFI (libmpfi-dev) under Boost.Multiprecision's mpfi_float: the rigorous real intervals.
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_library(MPFI_LIB mpfi REQUIRED)
add_library(MPFI::MPFI UNKNOWN IMPORTED)
set_target_properties(MPFI::MPFI PROPERTIES IMPORTED_LOCATION ${MPFI_LIB} INTERFACE_INCLUDE_DIRECTORIES ${MPFI_INCLUDE_DIR})
# Boost.Multiprecision and Boost.Interval (libboost-dev): header-only.
find_package(Boost 1.74 REQUIRED)

# The producer in layers, one target per folder of src/ (docs/design.md). A layer links only
# to the layers below it: core < mdp < solve < results < rates < stats < paper < sim < documents <
# output < figures < coq < report < pipeline < campaign < app.
set(TTQL_LAYERS core mdp solve results rates stats paper sim documents output figures coq report pipeline campaign app)
foreach(layer ${TTQL_LAYERS})
  add_subdirectory(src/${layer})
endforeach()
# Everything the producer has, for the executables, tests and benchmarks.
add_library(ttql INTERFACE)
target_link_libraries(ttql INTERFACE ttql_app)

add_executable(ttql-certify src/app/main.cpp)
target_link_libraries(ttql-certify PRIVATE ttql)
# Campaigns under mpirun/srun (docs/campaign.md): Open MPI and Boost.MPI where found (setup.sh
# installs them); without them the build works and a campaign runs locally, and says so.
option(TTQL_MPI "campaigns over MPI ranks where Open MPI and Boost.MPI are found" ON)
set(TTQL_HAVE_MPI OFF)
if(TTQL_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
  if(MPI_CXX_FOUND AND Boost_MPI_FOUND)
    set(TTQL_HAVE_MPI ON)
    target_sources(ttql-certify PRIVATE src/campaign/campaign_mpi.cpp)
    target_link_libraries(ttql-certify PRIVATE Boost::mpi Boost::serialization MPI::MPI_CXX)
  endif()
endif()
message(STATUS "ttql-certify campaign over MPI: ${TTQL_HAVE_MPI}")

add_executable(ttql-gen-pair examples/generator/gen_pair.cpp)
target_link_libraries(ttql-gen-pair PRIVATE ttql)

add_executable(bench-solvers bench/bench_solvers.cpp)
target_link_libraries(bench-solvers PRIVATE ttql)

add_subdirectory(checker)

# The DOM reader of the pair format, kept as the oracle of the streaming reader ttql-certify
# uses: tests and bench-input compare the two; nothing in src/ links it.
add_library(ttql_dom_pair_oracle STATIC tests/oracle/dom_pair_reader.cpp)
target_include_directories(ttql_dom_pair_oracle PUBLIC tests/oracle)
target_link_libraries(ttql_dom_pair_oracle PUBLIC ttql)

# The tests need Catch2; the main job does not (scripts/run-example.sh builds with it OFF).
option(TTQL_TESTS "build the tests (needs Catch2)" ON)
if(TTQL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_executable(bench-input bench/bench_input.cpp)
target_link_libraries(bench-input PRIVATE ttql ttql_dom_pair_oracle)

add_executable(bench-reference bench/bench_reference.cpp)
target_link_libraries(bench-reference PRIVATE ttql)

add_executable(bench-rates bench/bench_rates.cpp)
target_link_libraries(bench-rates PRIVATE ttql)

# The Coq library proofs/ (not part of `all`: it needs coqc; CI builds it through the
# coq_proofs_and_certificates test). `cmake --build build --target proofs`.
add_custom_target(proofs
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-coq.sh --library-only
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Coq: building and checking proofs/")

# `cmake --install build --prefix P`: the headers, the layer libraries, the programs and a
# package config, so that other CMake projects can `find_package(ttql)` and link `ttql::ttql`
# (tests/consumer/ builds one such project).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The public headers' inline directed-rounding helpers (core/rounding.hpp) are sound only when
# the code that includes them is compiled with these flags too: consumers inherit them.
target_compile_options(ttql_core INTERFACE -frounding-math -ffp-contract=off)
foreach(layer ${TTQL_LAYERS})
  set_target_properties(ttql_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()
list(TRANSFORM TTQL_LAYERS PREPEND ttql_ OUTPUT_VARIABLE TTQL_LAYER_TARGETS)
install(TARGETS ttql ${TTQL_LAYER_TARGETS} EXPORT ttqlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ttql-certify ttql-check ttql-gen-pair RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ttql DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(TTQL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ttql)
install(EXPORT ttqlTargets NAMESPACE ttql:: DESTINATION ${TTQL_CMAKE_DIR})
configure_package_config_file(cmake/ttqlConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ttqlConfig.cmake
  INSTALL_DESTINATION ${TTQL_CMAKE_DIR})
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ttqlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ttqlConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ttqlConfigVersion.cmake
  DESTINATION ${TTQL_CMAKE_DIR})
