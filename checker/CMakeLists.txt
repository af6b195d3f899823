# ttql-check: the independent certificate checker. It includes nothing from the producer
# (include/ttql, src/): a test greps for that. Dependencies: GMP, nlohmann-json, and
# OpenSSL's libcrypto for SHA-256 only.
add_library(ttql_check_core STATIC
  src/json_doc.cpp
  src/exact.cpp
  src/mdp_file.cpp
  src/verify_qstar.cpp
  src/verify_pair.cpp
  src/checker.cpp
  src/verify_rates.cpp
  src/verify_audit.cpp
)
target_include_directories(ttql_check_core PUBLIC src)
target_link_libraries(ttql_check_core PUBLIC nlohmann_json::nlohmann_json PkgConfig::GMPXX OpenSSL::Crypto ${MPFR_LIB})

add_executable(ttql-check src/main.cpp)
target_link_libraries(ttql-check PRIVATE ttql_check_core)
