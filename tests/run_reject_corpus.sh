#!/usr/bin/env bash
# The must-reject corpus: each tests/reject/<id>.json replaces one file of a valid base
# directory; ttql-check must then fail with the listed exit code and message.
# Usage: run_reject_corpus.sh TTQL_CHECK SOURCE_DIR
set -uo pipefail
check=$1 src=$2
status=0 count=0
for base in certs/hand-pair tests/reject/base-rounded; do
  "$check" "$src/$base" --mdp "$src/examples/hand-pair.json" > /dev/null \
    || { echo "FAIL: base $base does not verify"; status=1; }
done
while IFS=$'\t' read -r id base replaces target code part; do
  [[ -z $id || $id == \#* ]] && continue
  tmp=$(mktemp -d)
  cp -r "$src/$base/." "$tmp/"
  cp "$src/tests/reject/$id.json" "$tmp/$replaces"
  out=$("$check" "$tmp/$target" --mdp "$src/examples/hand-pair.json" 2>/dev/null)
  rc=$?
  count=$((count + 1))
  if [[ $rc != "$code" ]] || ! grep -qF -- "$part" <<< "$out"; then
    echo "FAIL: $id: exit $rc (want $code), output: $(grep -v ': verified$' <<< "$out" | head -3)"
    status=1
  else
    echo "ok: $id rejected with exit $rc"
  fi
  rm -rf "$tmp"
done < "$src/tests/reject/MANIFEST"
echo "$count corpus certificates checked"
exit $status
