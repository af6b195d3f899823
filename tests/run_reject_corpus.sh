#!/usr/bin/env bash
# The must-reject corpus (tests/reject/MANIFEST, written by make_corpus.py). Each entry turns a
# copy of a valid base directory into one forgery: it replaces one file with
# tests/reject/<id>.json or, when the file column is "@", lays the directory tests/reject/<id>/
# over the base and deletes the files its .delete lists. ttql-check must then exit with the
# listed code and print the listed message part. The optional last column holds ttql-check's
# arguments ({src}: the source directory; default --mdp {src}/examples/hand-pair.json).
# Usage: run_reject_corpus.sh TTQL_CHECK SOURCE_DIR
set -uo pipefail
check=$1 src=$2
status=0 count=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for base in certs/hand-pair certs/omega-counterexample tests/reject/base-rounded tests/reject/base-rates tests/reject/base-audit; do
  pair=$src/examples/$(basename "$base").json
  [[ $base == */base-rounded ]] && pair=$src/examples/small10x5.json
  [[ $base == */base-audit ]] && pair=$src/tests/reject/coin-flip-4x2.json
  args=(--rerun)
  [[ -f $pair ]] && args+=(--mdp "$pair")
  "$check" "$src/$base" "${args[@]}" > /dev/null || { echo "FAIL: base $base does not verify"; status=1; }
done
while IFS=$'\t' read -r id base replaces target code part args; do
  [[ -z $id || $id == \#* ]] && continue
  tmp=$work/$id
  mkdir -p "$tmp"
  cp -r "$src/$base/." "$tmp/"
  if [[ $replaces == @ ]]; then
    cp -r "$src/tests/reject/$id/." "$tmp/"
    if [[ -f $tmp/.delete ]]; then
      while read -r name; do rm -f "$tmp/$name"; done < "$tmp/.delete"
      rm "$tmp/.delete"
    fi
  else
    cp "$src/tests/reject/$id.json" "$tmp/$replaces"
  fi
  [[ -n $args ]] || args='--mdp {src}/examples/hand-pair.json'
  read -r -a argv <<< "$args"
  argv=("${argv[@]//\{src\}/$src}")
  out=$("$check" "$tmp/$target" "${argv[@]}" 2>/dev/null)
  rc=$?
  count=$((count + 1))
  if [[ $rc != "$code" ]] || ! grep -qF -- "$part" <<< "$out"; then
    echo "FAIL: $id: exit $rc (want $code), output: $(grep -v ': verified$' <<< "$out" | head -3)"
    status=1
  else
    echo "ok: $id rejected with exit $rc"
  fi
done < "$src/tests/reject/MANIFEST"
echo "$count corpus entries checked"
exit $status
