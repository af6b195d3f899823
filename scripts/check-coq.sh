#!/usr/bin/env bash
# Builds the Coq library proofs/, checks that it has no Admitted and no axiom outside
# proofs/assumptions-allowlist.txt, then runs coqc on every .v file under the given
# directories (default certs/), in parallel. Fails on any error.
# The first script of each kind also goes through Print Assumptions (seconds per call);
# every script is checked for forbidden words.
# Usage: check-coq.sh [--separate | --library-only] [DIR...]      Times per kind go to stdout (docs/benchmarks.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
proofs=$root/proofs
allow=$proofs/assumptions-allowlist.txt
separate=0 library_only=0
[[ ${1:-} == --separate ]] && { separate=1; shift; }
[[ ${1:-} == --library-only ]] && { library_only=1; shift; }
dirs=("$@")
((${#dirs[@]})) || dirs=("$root/certs")
command -v coqc >/dev/null || { echo "check-coq: coqc not found (run scripts/setup.sh)" >&2; exit 1; }

forbidden='\b(Admitted|admit|Axiom|Axioms|Parameter|Parameters|Conjecture|Unset Guard Checking)\b'
check_words() {  # file...
  if grep -nE "$forbidden" "$@"; then echo "check-coq: forbidden word above" >&2; exit 1; fi
}
# Names printed by Print Assumptions (lines at column 0 other than the header) must match the allowlist.
check_assumptions() {  # coqc-output-file what
  local bad=0 name
  while read -r name; do
    local ok=0 pat
    while read -r pat; do
      [[ -z $pat || $pat == \#* ]] && continue
      # shellcheck disable=SC2053
      [[ $name == $pat ]] && ok=1 && break
    done <"$allow"
    ((ok)) || { echo "check-coq: $2 rests on an axiom outside the allowlist: $name" >&2; bad=1; }
  done < <(grep -E '^[A-Za-z]' "$1" | grep -v '^Axioms:' | grep -v '^Closed under the global context' | sed 's/ .*//' | sort -u)
  return $bad
}

elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { print b - a }'; }

# 1. The library.
check_words "$proofs"/*.v
start=$(date +%s.%N)
# flock: two checks started at once (ctest -j) must not build the library together.
(cd "$proofs" && flock .build-lock sh -c 'coq_makefile -f _CoqProject -o CoqMakefile >/dev/null && make -s -f CoqMakefile -j "$(nproc)" >/dev/null')
out=$(mktemp)
trap 'rm -rf "$out" "${work:-}"' EXIT
(cd "$proofs" && coqc -R . TTQL MainTheorems.v) >"$out"
check_assumptions "$out" "proofs/"
printf 'proofs/: built and checked in %.1f s\n' "$(elapsed "$start")"
((library_only)) && exit 0

# 2. Per-instance scripts, compiled in a scratch directory so that certs/ stays clean.
# Default: one batch file per directory and set of imports, each script's body inside its
# own Module, the imports hoisted once: the same Coq text without paying coqc's start-up
# (about a second) per file. A failing batch is re-run file by file to name the
# culprit. --separate compiles every file on its own.
work=$(mktemp -d)
mapfile -t files < <(find "${dirs[@]}" -name '*.v' | sort)
((${#files[@]})) || { echo "check-coq: no .v files under ${dirs[*]}"; exit 0; }
check_words "${files[@]}"
# kind = file name without its parameters: qstar, prop1, thm3-middle, thm2-printed, ...
kind_of() { basename "$1" .v | sed -E 's/_(c[0-9].*|g[12]_.*|P[12]_.*|source|target)$//'; }
is_import() { [[ $1 == From\ * || $1 == Import\ * || $1 == Open\ Scope* || $1 == Require\ * ]]; }
declare -A batch_of sampled
nb=0
for f in "${files[@]}"; do
  key="$(dirname "$f")|$(grep -E '^(From|Import|Require|Open Scope) ' "$f" | md5sum)"
  if ((separate)) || [[ -z ${batch_of[$key]:-} ]]; then
    batch_of[$key]=$nb; mkdir -p "$work/$nb"; : >"$work/$nb/members"; nb=$((nb + 1))
  fi
  b=${batch_of[$key]}
  echo "$f" >>"$work/$b/members"
done
for ((b = 0; b < nb; b++)); do
  m=0; : >"$work/$b/head"; : >"$work/$b/body"
  while read -r f; do
    while IFS= read -r line; do
      if is_import "$line"; then grep -qxF "$line" "$work/$b/head" || echo "$line" >>"$work/$b/head"; fi
    done <"$f"
    { echo "Module F$m."; while IFS= read -r line; do is_import "$line" || echo "$line"; done <"$f"; echo "End F$m."; } >>"$work/$b/body"
    k=$(kind_of "$f")
    if [[ -z ${sampled[$k]:-} ]]; then sampled[$k]=1; echo "Print Assumptions F$m.all_rows." >>"$work/$b/body"; touch "$work/$b/sampled"; fi
    m=$((m + 1))
  done <"$work/$b/members"
  cat "$work/$b/head" "$work/$b/body" >"$work/$b/Batch.v"
done
compile_one() {  # batch directory
  local d=$1 t0
  t0=$(date +%s.%N)
  if (cd "$d" && coqc -R "$PROOFS" TTQL -q Batch.v >output 2>&1); then
    echo "ok $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')" >"$d/status"
  else
    echo FAIL >"$d/status"
  fi
}
export -f compile_one
export PROOFS=$proofs
start=$(date +%s.%N)
find "$work" -mindepth 1 -maxdepth 1 -type d | xargs -P "$(nproc)" -I{} bash -c 'compile_one {}'
status=0
declare -A ktime kcount
for ((b = 0; b < nb; b++)); do
  read -r st secs <"$work/$b/status"
  first=$(head -1 "$work/$b/members")
  if [[ $st != ok ]]; then
    status=1
    while read -r f; do  # name the failing files
      d=$(mktemp -d -p "$work"); cp "$f" "$d/Instance.v"
      (cd "$d" && coqc -R "$proofs" TTQL -q Instance.v >output 2>&1) || { echo "FAIL: coqc $f"; sed 's/^/  /' "$d/output" | head -20; }
    done <"$work/$b/members"
    continue
  fi
  if [[ -e $work/$b/sampled ]] && ! check_assumptions "$work/$b/output" "$first"; then status=1; fi
  k=$(while read -r f; do kind_of "$f"; done <"$work/$b/members" | sort -u | paste -sd+)
  ktime[$k]=$(awk -v a="${ktime[$k]:-0}" -v b="$secs" 'BEGIN { print a + b }')
  kcount[$k]=$((${kcount[$k]:-0} + $(wc -l <"$work/$b/members")))
done
for k in $(printf '%s\n' "${!kcount[@]}" | sort); do
  printf 'coqc %-44s %3d files, %6.2f s in all, %5.2f s per file\n' "$k" "${kcount[$k]}" "${ktime[$k]}" "$(awk -v a="${ktime[$k]}" -v b="${kcount[$k]}" 'BEGIN { print a / b }')"
done
printf 'coqc: %d scripts in %d batches, %.1f s wall time (%d workers)\n' "${#files[@]}" "$nb" "$(elapsed "$start")" "$(nproc)"
((status == 0)) || { echo "check-coq: FAILED" >&2; exit 1; }
echo "check-coq: all proofs and scripts checked"
