# Exact rationals, intervals, directed rounding, strict JSON, errors: no other layer below.
add_library(ttql_core STATIC
  compact_rational.cpp
  decide.cpp
  dyadic_rounding.cpp
  errors.cpp
  excerpt.cpp
  interval.cpp
  json_reader.cpp
  memory.cpp
  json_keys.cpp
  outward_double.cpp
  rational.cpp
  real_hull.cpp
  real_interval.cpp
  rounding.cpp
  sha256.cpp
)
target_link_libraries(ttql_core PUBLIC PkgConfig::GMP MPFI::MPFI MPFR::MPFR Boost::headers
  nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
target_include_directories(ttql_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_definitions(ttql_core PUBLIC TTQL_VERSION="${PROJECT_VERSION}")
