#!/usr/bin/env bash
# scripts/check-coq.sh accepts the scripts of tests/coq/accept/ and rejects each script of
# tests/coq/reject/ for the reason given below (each one passed the check before issue 12).
# These directories are no ttql-certify runs: the word filter and coqchk decide (the attacks
# on a generated pair.v, which regeneration rejects, are tests/coq_attacks.sh).
# Usage: coq_scripts.sh SOURCE_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
check=$src/scripts/check-coq.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bash "$check" --library-only >/dev/null

status=0
if bash "$check" "$src/tests/coq/accept" >"$work/accept.log" 2>&1; then
  echo "ok: tests/coq/accept is accepted"
else
  echo "FAIL: tests/coq/accept is rejected"; sed 's/^/  /' "$work/accept.log"; status=1
fi

# rejected CASE REASON [OPTION]: CASE.v (under a script's name) makes the check fail with
# REASON on stderr (with OPTION, e.g. --no-word-filter: coqchk alone).
rejected() {
  local case=$1 reason=$2 d
  d=$work/$case${3:-}; mkdir -p "$d"
  cp "$src/tests/coq/reject/$case.v" "$d/thm1_rhs_c3_5.v"
  if bash "$check" ${3:-} "$d" >"$d/log" 2>&1; then
    echo "FAIL: $case was accepted"; status=1
  elif ! grep -qF "$reason" "$d/log"; then
    echo "FAIL: $case was rejected, but not for: $reason"; sed 's/^/  /' "$d/log" | head -20; status=1
  else
    echo "ok: $case rejected ($reason)"
  fi
}
rejected hypothesis_cheat "forbidden word"
rejected hypothesis_cheat "rests on an axiom outside the allowlist: Dev0.thm1_rhs_c3_5.cheat" --no-word-filter
rejected section_variable "forbidden word"
rejected context_cheat "forbidden word"
rejected module_escape "forbidden word"
rejected string_hides_declaration "string literal"
rejected imported_axiom "rests on an axiom outside the allowlist: Coq.Logic.ProofIrrelevance.proof_irrelevance"
rejected hidden_from_all_rows "rests on an axiom outside the allowlist: Coq.Logic.ProofIrrelevance.proof_irrelevance"
exit $status
