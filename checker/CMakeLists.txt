# ttql-check: the independent certificate checker. It includes nothing from the producer
# (include/ttql, src/): a test greps for that. Its trusted base (docs/certificate-spec.md):
# GMP, MPFR, MPFI (the rates and audit rules' intervals), RapidJSON (not the producer's nlohmann-json) and
# OpenSSL's libcrypto for SHA-256.
find_package(RapidJSON REQUIRED)
add_library(ttql_check_core STATIC
  src/json_doc.cpp
  src/json_parse.cpp
  src/rationals.cpp
  src/pair_rows.cpp
  src/qstar_rows.cpp
  src/residual128.cpp
  src/exact.cpp
  src/mdp_file.cpp
  src/verify_qstar.cpp
  src/verify_pair.cpp
  src/checker.cpp
  src/verify_directory.cpp
  src/verify_rates.cpp
  src/audit_stats.cpp
  src/verify_audit.cpp
  src/rerun_audit.cpp
  src/verify_campaign.cpp
  src/campaign_summary.cpp
)
target_include_directories(ttql_check_core PUBLIC src)
target_include_directories(ttql_check_core SYSTEM PUBLIC ${RAPIDJSON_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(ttql_check_core PUBLIC PkgConfig::GMPXX OpenSSL::Crypto MPFI::MPFI ${MPFR_LIB} Threads::Threads)

add_executable(ttql-check src/main.cpp)
target_compile_definitions(ttql-check PRIVATE TTQL_CHECK_VERSION="${PROJECT_VERSION}")
target_link_libraries(ttql-check PRIVATE ttql_check_core)
