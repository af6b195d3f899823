#!/usr/bin/env bash
# The main job on a bundled example: certify the hand-checkable pair and print its verdicts.
# Builds only ttql-certify (scripts/build.sh --minimal); build output goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --minimal >&2
rc=0
build/ttql-certify examples/hand-pair.json --out build/example-certs/hand-pair || rc=$?
exit $rc
