#!/usr/bin/env bash
# The standing fuzz campaign on valid input (issue 17, docs/testing.md): seeded random pairs
# (ttql-fuzz-pair SEED) through the *default* ttql-certify command, each under a memory and a
# time bound, must exit 0 or 3, and ttql-check DIR --mdp PAIR must then exit 0.
# Usage: fuzz_valid_input.sh FUZZ_PAIR TTQL_CERTIFY TTQL_CHECK FIRST_SEED COUNT [JOBS]
# Bounds: FUZZ_MEMORY_KIB (ulimit -v, default 4 GiB) and FUZZ_SECONDS (per command, default
# 300). Failing pairs are kept, named by seed, in FUZZ_KEEP (default: a new temporary
# directory, printed). Prints one line per failure and a summary; exit 1 if any failed.
set -uo pipefail
export gen=$1 certify=$2 check=$3
first=$4 count=$5 jobs=${6:-1}
export memory=${FUZZ_MEMORY_KIB:-4194304} seconds=${FUZZ_SECONDS:-300}
export work; work=$(mktemp -d)
export keep=${FUZZ_KEEP:-$work/failures}
mkdir -p "$keep"

one() {
  local seed=$1 dir=$work/$1 rc crc t0 t1 t2
  mkdir -p "$dir"
  "$gen" "$seed" > "$dir/pair.json" || { echo "FAIL $seed generator"; return; }
  t0=$(date +%s%N)
  (ulimit -v "$memory"; exec timeout "$seconds" "$certify" "$dir/pair.json" --out "$dir/out" -q) > /dev/null 2> "$dir/certify.err"
  rc=$?
  t1=$(date +%s%N)
  if [[ $rc != 0 && $rc != 3 ]]; then
    cp "$dir/pair.json" "$keep/pair-$seed.json"
    echo "FAIL $seed certify-exit $rc $(tail -c 300 "$dir/certify.err" | tr '\n' ' ')"
    rm -rf "$dir"
    return
  fi
  (ulimit -v "$memory"; exec timeout "$seconds" "$check" "$dir/out" --mdp "$dir/pair.json") > "$dir/check.out" 2>&1
  crc=$?
  t2=$(date +%s%N)
  if [[ $crc != 0 ]]; then
    cp "$dir/pair.json" "$keep/pair-$seed.json"
    echo "FAIL $seed check-exit $crc $(grep -v ': verified$' "$dir/check.out" | head -3 | cut -c1-200 | tr '\n' ' ')"
  else
    echo "ok $seed exit $rc certify_ms $(((t1 - t0) / 1000000)) check_ms $(((t2 - t1) / 1000000))"
  fi
  rm -rf "$dir"
}
export -f one

started=$(date +%s)
seq "$first" $((first + count - 1)) | xargs -P "$jobs" -I{} bash -c 'one {}' > "$work/log"
elapsed=$(($(date +%s) - started))
grep '^FAIL' "$work/log"
failures=$(grep -c '^FAIL' "$work/log")
awk -v n="$count" -v s="$elapsed" -v f="$failures" '
  /^ok/ { ok++; code[$4]++; c = $6 + 0; k = $8 + 0;
          if (c > cmax) { cmax = c; cseed = $2 } if (k > kmax) { kmax = k; kseed = $2 } ct += c; kt += k }
  END { printf "%d pairs in %d s: %d passed (exit 0: %d, exit 3: %d), %d failed\n", n, s, ok, code[0], code[3], f;
        if (ok) printf "ttql-certify: mean %.0f ms, max %d ms (seed %s); ttql-check: mean %.0f ms, max %d ms (seed %s)\n",
                       ct / ok, cmax, cseed, kt / ok, kmax, kseed }' "$work/log"
if ((failures > 0)); then
  echo "failing pairs kept in $keep"
  exit 1
fi
rm -rf "$work"
