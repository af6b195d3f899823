#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), then configures and builds into build/.
#   build.sh            everything: the programs, the tests, the benchmarks
#   build.sh --minimal  only ttql-certify, without the tests (no Catch2 needed)
set -euo pipefail
cd "$(dirname "$0")/.."
case ${1:-} in
  --minimal)
    bash scripts/setup.sh --minimal
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTTQL_TESTS=OFF >/dev/null
    cmake --build build -j "$(nproc)" --target ttql-certify ;;
  "")
    bash scripts/setup.sh
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTTQL_TESTS=ON >/dev/null
    cmake --build build -j "$(nproc)" ;;
  *) echo "usage: build.sh [--minimal]" >&2; exit 2 ;;
esac
