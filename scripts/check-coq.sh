#!/usr/bin/env bash
# Builds the Coq library proofs/ and compiles every .v file under the given directories
# (default: certs/, the per-pair developments pair.v and the scripts) against it.  Fails on any error.
# - Words that let a file assume instead of prove (Admitted, admit, Axiom, Parameter,
#   Hypothesis, Variable, Context, Conjecture, Abort, ...) are rejected anywhere in proofs/ and
#   in every script, comments included.  Scripts may not use the commands that would escape
#   the batch wrapper or change what Print Assumptions prints either (Module, Section, Set, ...).
# - Print Assumptions covers every named declaration: each theorem of the library (one call
#   per name) and every Theorem, Lemma, Definition, ... of every script (one call per batch,
#   over a term that mentions them all).  Only proofs/assumptions-allowlist.txt may appear.
# Usage: check-coq.sh [--separate] [--library-only | --scripts-only] [DIR...]
#   --separate      compile every script on its own instead of in batches
#   --library-only  build and check proofs/ only
#   --scripts-only  build proofs/ but skip its checks (the tests check it once, then many script sets)
# Times per kind go to stdout (docs/benchmarks.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
proofs=$root/proofs
# shellcheck source=scripts/coq-common.sh
source "$root/scripts/coq-common.sh"
separate=0 library_only=0 scripts_only=0
while [[ ${1:-} == --* ]]; do
  case $1 in
    --separate) separate=1 ;;
    --library-only) library_only=1 ;;
    --scripts-only) scripts_only=1 ;;
    *) echo "check-coq: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
dirs=("$@")
((${#dirs[@]})) || dirs=("$root/certs")
command -v coqc >/dev/null || { echo "check-coq: coqc not found (run scripts/setup.sh)" >&2; exit 1; }
command -v perl >/dev/null || { echo "check-coq: perl not found" >&2; exit 1; }

assume_words='Admitted|admit|Admit|Abort|Axiom|Axioms|Parameter|Parameters|Conjecture|Conjectures|Hypothesis|Hypotheses|Variable|Variables|Context|Primitive|Declare|Unset|Load|bypass_check'
script_words='Module|End|Section|Set|Local|Global|Export|Redirect|Drop|Goal|Program|Obligation|Extract'
check_words() {  # regex file...
  local re=$1; shift
  if grep -nwE "$re" "$@"; then echo "check-coq: forbidden word above" >&2; exit 1; fi
}
# Scripts have no string literals: a string could hide a declaration from the name scan below.
check_no_strings() {  # file...
  if grep -n '"' "$@"; then echo "check-coq: string literal above (not allowed in scripts)" >&2; exit 1; fi
}

elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { print b - a }'; }

# 1. The library: build, then Print Assumptions on every declaration of every file.
check_words "$assume_words" "$proofs"/*.v
start=$(date +%s.%N)
# flock: two checks started at once (ctest -j) must not build the library together.
(cd "$proofs" && flock .build-lock sh -c 'coq_makefile -f _CoqProject -o CoqMakefile >/dev/null && make -s -f CoqMakefile -j "$(nproc)" >/dev/null')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check_library() {  # Print Assumptions over every declaration of proofs/
  mapfile -t modules < <(sed -n 's/^\([A-Za-z0-9_]*\)\.v$/\1/p' "$proofs/_CoqProject")
  for mod in "${modules[@]}"; do declared_names "$proofs/$mod.v" | sed "s/^/TTQL.$mod./"; done >"$work/library.names"
  # One Print Assumptions over a term that mentions every declaration (each call walks the reals
  # library again, about half a second); if it fails, one call per name says which.
  { echo "From TTQL Require ${modules[*]}."
    printf 'Definition library_checked : True :=%s I.\nPrint Assumptions library_checked.\n' \
      "$(sed 's/^/ let _ := @/; s/$/ in/' "$work/library.names" | tr -d '\n')"; } >"$work/Library.v"
  (cd "$work" && coqc -R "$proofs" TTQL -q Library.v) >"$work/library.out" 2>&1 ||
    { head -20 "$work/library.out" >&2; echo "check-coq: FAILED (Print Assumptions of proofs/)" >&2; exit 1; }
  if ! check_assumptions "$work/library.out" "proofs/" 2>/dev/null; then
    { echo "From TTQL Require ${modules[*]}."; sed 's/^/Print Assumptions /; s/$/./' "$work/library.names"; } >"$work/Each.v"
    (cd "$work" && coqc -R "$proofs" TTQL -q Each.v) >"$work/each.out"
    check_assumptions "$work/each.out" "proofs/" || true
    echo "check-coq: FAILED (proofs/)" >&2; exit 1
  fi
  printf 'proofs/: built, %d declarations checked in %.1f s\n' "$(wc -l <"$work/library.names")" "$(elapsed "$start")"
}
((scripts_only)) || check_library
((library_only)) && exit 0

# 2. Per-instance scripts, compiled in a scratch directory so that the checked directories stay clean.
# Default: one batch file per directory and set of imports, each script's body inside its
# own Module, the imports hoisted once: the same Coq text without paying coqc's start-up
# (about a second) per file.  A failing batch is re-run file by file to name the culprit.
mapfile -t files < <(find "${dirs[@]}" -name '*.v' | sort)
((${#files[@]})) || { echo "check-coq: no .v files under ${dirs[*]}"; exit 0; }
check_words "$assume_words|$script_words" "${files[@]}"
check_no_strings "${files[@]}"
# kind = file name without its parameters: pair, thm1_rhs, ...
kind_of() { basename "$1" .v | sed -E 's/_(c[0-9].*|g[12]_.*|P[12]_.*|source|target)$//'; }
# The leading imports of a file (before anything else but comments and blank lines) are
# hoisted to the batch head; an import further down stays where it is, so that the batch
# reads every line as the file alone does.
header_of() {  # file: its leading import lines
  awk '/^[ \t]*$/ { next } incomment { if (/\*\)/) incomment = 0; next }
       /^\(\*/ { if (!/\*\)/) incomment = 1; next }
       /^(From|Import|Require|Open Scope) / { print; next } { exit }' "$1"
}
body_of() {  # file: everything but its leading import lines
  awk 'done { print; next } /^[ \t]*$/ { print; next } incomment { print; if (/\*\)/) incomment = 0; next }
       /^\(\*/ { print; if (!/\*\)/) incomment = 1; next }
       /^(From|Import|Require|Open Scope) / { next } { done = 1; print }' "$1"
}
# wrap FILE MODULE: the file's body inside Module MODULE, then a term naming every declaration.
wrap() {
  local f=$1 mod=$2 line
  echo "Module $mod."
  body_of "$f"
  echo "End $mod."
  { printf 'Definition %s_checked : True :=' "$mod"
    declared_names "$f" | sed "s/^/ let _ := @$mod./; s/\$/ in/" | tr -d '\n'
    echo ' I.'
  } 
}
declare -A batch_of
nb=0
for f in "${files[@]}"; do
  key="$(dirname "$f")|$(header_of "$f" | md5sum)"
  if ((separate)) || [[ -z ${batch_of[$key]:-} ]]; then
    batch_of[$key]=$nb; mkdir -p "$work/$nb"; : >"$work/$nb/members"; nb=$((nb + 1))
  fi
  echo "$f" >>"$work/${batch_of[$key]}/members"
done
for ((b = 0; b < nb; b++)); do
  m=0; : >"$work/$b/head"; : >"$work/$b/body"; : >"$work/$b/checked"
  while read -r f; do
    while IFS= read -r line; do
      grep -qxF "$line" "$work/$b/head" || echo "$line" >>"$work/$b/head"
    done < <(header_of "$f")
    wrap "$f" "F$m" >>"$work/$b/body"
    echo " let _ := F${m}_checked in" >>"$work/$b/checked"
    m=$((m + 1))
  done <"$work/$b/members"
  # One Print Assumptions per batch, over one term that mentions every declaration of every file.
  { cat "$work/$b/head" "$work/$b/body"
    printf 'Definition batch_checked : True :=%s I.\nPrint Assumptions batch_checked.\n' "$(tr -d '\n' <"$work/$b/checked")"
  } >"$work/$b/Batch.v"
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
# name_culprits BATCH: compile each member on its own, with its own Print Assumptions.
name_culprits() {
  local f d
  while read -r f; do
    d=$(mktemp -d -p "$work")
    { header_of "$f"; wrap "$f" F0; echo "Print Assumptions F0_checked."; } >"$d/Instance.v"
    if ! (cd "$d" && coqc -R "$proofs" TTQL -q Instance.v >output 2>&1); then
      echo "FAIL: coqc $f"; sed 's/^/  /' "$d/output" | head -20
    else
      check_assumptions "$d/output" "$f" || true
    fi
  done <"$work/$1/members"
}
for ((b = 0; b < nb; b++)); do
  read -r st secs <"$work/$b/status"
  if [[ $st != ok ]]; then status=1; name_culprits "$b"; continue; fi
  if ! check_assumptions "$work/$b/output" "batch of $(head -1 "$work/$b/members")" 2>/dev/null; then
    status=1; name_culprits "$b"; continue
  fi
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
