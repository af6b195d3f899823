#!/usr/bin/env bash
# Regenerates the certificates of every bundled example (examples/*.json) and, with
# --check, fails on any byte of difference from the committed certs/<name>/.
# The examples listed in certs/NOT-COMMITTED are regenerated but not committed (they would
# take certs/ past its 5 MB): --check runs them and has TTQL_CHECK verify their directories.
# Usage: regenerate_certs.sh TTQL_CERTIFY SOURCE_DIR [--check TTQL_CHECK]
set -euo pipefail
tool=$1 src=$2 mode=${3:-write} checker=${4:-}
status=0
[[ -f $src/certs/NOT-COMMITTED ]] || { echo "FAIL: $src/certs/NOT-COMMITTED is missing"; exit 1; }
not_committed=" $(grep -v '^#' "$src/certs/NOT-COMMITTED" | tr '\n' ' ' || true) "
for pair in "$src"/examples/*.json; do
  name=$(basename "$pair" .json)
  if [[ $not_committed == *" $name "* ]]; then
    [[ $mode == --check ]] || continue
    out=$(mktemp -d)
    rc=0
    "$tool" "$pair" --out "$out/$name" --coq -q >/dev/null || rc=$?
    if ((rc != 0 && rc != 3)); then echo "FAIL: $name: ttql-certify exited $rc"; status=1
    elif [[ -z $checker ]]; then echo "FAIL: $name is not committed: --check needs TTQL_CHECK to verify it"; status=1
    elif ! "$checker" "$out/$name" --mdp "$pair" >/dev/null; then echo "FAIL: ttql-check does not verify $name"; status=1
    else echo "ok: $name (not committed) regenerated and verified by ttql-check"; fi
    rm -rf "$out"
    continue
  fi
  if [[ $mode == --check ]]; then
    out=$(mktemp -d)
    rc=0
    "$tool" "$pair" --out "$out/$name" --coq -q >/dev/null || rc=$?
    if ((rc != 0 && rc != 3)); then echo "FAIL: $name: ttql-certify exited $rc"; status=1; continue; fi
    if ! diff -r -q "$src/certs/$name" "$out/$name"; then
      echo "FAIL: certs/$name differs from what the code writes now (run: bash tests/regenerate_certs.sh build/ttql-certify . )"
      status=1
    else
      echo "ok: certs/$name reproduced byte for byte"
    fi
    rm -rf "$out"
  else
    rc=0
    "$tool" "$pair" --out "$src/certs/$name" --coq -q >/dev/null || rc=$?
    if ((rc != 0 && rc != 3)); then echo "FAIL: $name: exit $rc"; status=1; fi
  fi
done
# The Theorem 1 audit search (seeded): the same counts on every machine.
out=$(mktemp -d)
if [[ $mode == --check ]]; then
  if ! "$tool" audit --search --out "$out/thm1-audit" -q >/dev/null; then echo "FAIL: audit --search"; status=1
  elif ! diff -r -q "$src/certs/thm1-audit" "$out/thm1-audit"; then echo "FAIL: certs/thm1-audit differs"; status=1
  else echo "ok: certs/thm1-audit reproduced byte for byte"; fi
else
  "$tool" audit --search --out "$src/certs/thm1-audit" -q >/dev/null || status=1
fi
rm -rf "$out"
exit $status
