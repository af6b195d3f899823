#!/usr/bin/env bash
# The Coq data of proofs/examples/hand_pair.v are examples/hand-pair.json: ttql-certify parses
# the JSON and writes its own Coq scripts (qstar_source.v, qstar_target.v, rational lists),
# and Coq checks, entry by entry, that both denote the same MDPs (Data.agrees_with; both sides
# also pass their shape checks, so no list is longer than the index set).
# Usage: coq_hand_pair_data.sh TTQL_CERTIFY SOURCE_DIR
set -euo pipefail
tool=$1 src=$(cd "$2" && pwd)
bash "$src/scripts/check-coq.sh" --library-only >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" "$src/examples/hand-pair.json" --out "$work/certs" --coq --no-rates -q >/dev/null
cp "$work/certs/qstar_source.v" "$work/Src.v"
cp "$work/certs/qstar_target.v" "$work/Tgt.v"
cp "$src/proofs/examples/hand_pair.v" "$work/HandPair.v"
cat >"$work/Agree.v" <<'COQ'
From TTQL Require Import QBellman Data.
Require Src Tgt HandPair.
Example source_agrees : agrees_with HandPair.D1 Src.M = true /\ check_well_formed Src.M = true /\ check_wfZ HandPair.D1 = true.
Proof. vm_compute. repeat split. Qed.
Example target_agrees : agrees_with HandPair.D2 Tgt.M = true /\ check_well_formed Tgt.M = true /\ check_wfZ HandPair.D2 = true.
Proof. vm_compute. repeat split. Qed.
COQ
cd "$work"
for f in Src Tgt HandPair Agree; do
  coqc -R "$src/proofs" TTQL -R . "" -q "$f.v" >"$f.log" 2>&1 || { echo "FAIL: $f.v"; sed 's/^/  /' "$f.log" | head -20; exit 1; }
done
echo "ok: the data of proofs/examples/hand_pair.v are those of examples/hand-pair.json"
