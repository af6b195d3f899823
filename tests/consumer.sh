#!/usr/bin/env bash
# Installs the built tree into a temporary prefix, builds tests/consumer/ against it with
# find_package(ttql), and certifies the hand pair through the public API: Delta = 89/228.
# Usage: consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ttql-consumer-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in include/ttql/pipeline/certify_pair.hpp lib/cmake/ttql/ttqlConfig.cmake lib/cmake/ttql/ttqlConfigVersion.cmake \
         lib/cmake/ttql/ttqlTargets.cmake bin/ttql-certify bin/ttql-check; do
  [[ -e $tmp/prefix/$f ]] || { echo "consumer: $f not installed" >&2; exit 1; }
done
# Nothing of the build or source tree may leak into the installed package.
if grep -rlF -e "$src" -e "$(cd "$build" && pwd)" "$tmp/prefix/lib/cmake/ttql"; then
  echo "consumer: the installed package config refers to the build or source tree" >&2; exit 1
fi
# Code that includes the directed-rounding helpers must be compiled as ttql is.
grep -q 'INTERFACE_COMPILE_OPTIONS "-frounding-math;-ffp-contract=off"' "$tmp/prefix/lib/cmake/ttql/ttqlTargets.cmake" ||
  { echo "consumer: ttql::core does not pass -frounding-math -ffp-contract=off on to its users" >&2; exit 1; }
cmake -S "$src/tests/consumer" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/build" -j 2 >/dev/null
"$tmp/build/consumer" "$src/examples/hand-pair.json" 89/228
# The installed ttql-certify finds the installed ttql-check beside it.
"$tmp/prefix/bin/ttql-certify" report "$src/certs/hand-pair" --mdp "$src/examples/hand-pair.json" --proofs "$src/proofs" \
  --out "$tmp/report.html" 2>/dev/null
grep -q 'id="results-table"' "$tmp/report.html"
echo "consumer: built against the installed ttql and certified Delta = 89/228"
