#!/usr/bin/env bash
# Fuzzes ttql-check's parser and rules with libFuzzer for a bounded time (default 60 s),
# seeded with the committed certificates and the must-reject corpus, whose limit entries
# (r15-*) start the search at the spec's resource limits: every input must end within 10 s.
# Needs Debian's clang and libclang-rt-14-dev (installed here if missing).
# Usage: scripts/fuzz-checker.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' ||
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev; break; }
done
out=build-fuzz
mkdir -p "$out/corpus"
for f in certs/hand-pair/*.json certs/thm1-audit/thm1-audit-*.json tests/reject/*.json tests/reject/*/*.json; do
  cp "$f" "$out/corpus/$(echo "$f" | tr / _)"
done
clang++ -std=c++20 -g -O1 -frounding-math -ffp-contract=off -fsanitize=fuzzer,address,undefined -DTTQL_SOURCE_DIR="\"$PWD\"" \
  -Ichecker/src checker/fuzz/fuzz_check.cpp $(ls checker/src/*.cpp | grep -v '/main.cpp$') \
  -lgmpxx -lgmp -lmpfr -lcrypto -o "$out/fuzz_check"
"$out/fuzz_check" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 "$out/corpus" 2>&1 | tail -5
