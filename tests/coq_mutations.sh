#!/usr/bin/env bash
# Generated Coq scripts must prove exactly what they state: each script below compiles
# as generated, and fails to compile after one number in it is edited.
# Usage: coq_mutations.sh TTQL_CERTIFY SOURCE_DIR
set -euo pipefail
tool=$1 src=$(cd "$2" && pwd)
bash "$src/scripts/check-coq.sh" --library-only >/dev/null  # the scripts compile against proofs/ (built under a lock)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" "$src/examples/hand-pair.json" --out "$work/hand" --coq -q >/dev/null
"$tool" "$src/examples/omega-counterexample.json" --out "$work/omega" --coq --no-rates -q >/dev/null || true
"$tool" rates --gamma-beta 1/2 --n 1..4 --lemma2 2:2,3:7 --out "$work/rates" --coq -q >/dev/null

status=0
compiles() {  # file
  local d; d=$(mktemp -d -p "$work"); cp "$1" "$d/I.v"
  (cd "$d" && coqc -R "$src/proofs" TTQL -q I.v >/dev/null 2>&1)
}
# mutate FILE SED-EXPRESSION WHAT: the file compiles; the edited copy differs and does not.
mutate() {
  local f=$1 expr=$2 what=$3 m
  [[ -f $f ]] || { echo "FAIL: $f was not generated"; status=1; return; }
  if ! compiles "$f"; then echo "FAIL: $(basename "$f") does not compile as generated"; status=1; return; fi
  m="$work/mutant-$(basename "$f")"
  sed -E "$expr" "$f" >"$m"
  if cmp -s "$f" "$m"; then echo "FAIL: the edit '$expr' changed nothing in $(basename "$f")"; status=1; return; fi
  if compiles "$m"; then echo "FAIL: $(basename "$f") still compiles after: $what"; status=1
  else echo "ok: $(basename "$f") compiles; after '$what' coqc fails"; fi
}
mutate "$work/hand/prop1_g1_g2_r1_r2_induced.v" 's/^(Definition delta_hi : Q := \()([0-9]+)/\1\29/' \
  "Delta's upper end times ten"
v=$(grep -l 'prop1_instance : forall Delta, delta_lo <= Delta <= delta_hi -> ~' "$work/omega"/prop1_*.v | head -1)
mutate "$v" 's/^(Definition delta_lo : Q := \()[0-9]+/\11/' "Delta's lower end set to 1/den"
mutate "$work/hand/qstar_source.v" '0,/^Definition Qstar/!{0,/\(([0-9]+) #/s//(\19 #/}' "the first Q* entry changed"
mutate "$work/rates/thm3_middle_c1_2.v" 's/^(Theorem thm3_middle_n3 : .*) \(N.to_nat 3%N\) <=/\1 (N.to_nat 2%N) <=/' \
  "n = 3 replaced by n = 2 on the left"
mutate "$work/hand/thm2_printed_c3_5.v" 's/^(Theorem thm2_printed_n3 : .*thm2_printed_rhs c) 3\./\1 30./' \
  "the right-hand side's n = 3 replaced by 30"
mutate "$work/hand/thm1_rhs_c3_5.v" 's/^(Theorem thm1_rhs_n2 : \()([0-9]+)/\1\20/' "row n = 2's lower end times ten"
mutate "$work/rates/lemma2_hypothesis_conclusion.v" 's/^Theorem lemma2_hypothesis_2_2 : ~ \(2 < 2\)%N\./Theorem lemma2_hypothesis_2_2 : ~ (2 < 3)%N./' \
  "b = 2 replaced by 3 in a violated hypothesis"
exit $status
