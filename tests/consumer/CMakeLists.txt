# A project that builds on an installed ttql: find_package(ttql), link ttql::ttql, certify a
# pair through the public API. tests/consumer.sh builds it against a temporary prefix.
cmake_minimum_required(VERSION 3.25)
project(ttql_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# No floating-point flags here: ttql::ttql brings -frounding-math -ffp-contract=off itself.
find_package(ttql 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ttql::ttql)
