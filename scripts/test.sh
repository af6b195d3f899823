#!/usr/bin/env bash
# Installs, builds, and runs every test (unit tests, CLI tests, certificate regeneration).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest -j "$(nproc)" --output-on-failure
