#!/usr/bin/env bash
# ttql-certify campaign under mpirun (docs/campaign.md): -n 1, 2 and 3 give the bytes of a local
# run; a rank killed mid-way leaves its finished tasks, and the rerun does only the rest. In a
# build without MPI, rank 0 runs the campaign locally and says so, the other ranks leave.
# Usage: campaign_mpi.sh TTQL_CERTIFY HAVE_MPI(ON|OFF). Exit 77 (skipped) if mpirun is absent.
set -uo pipefail
tool=$(realpath "$1") have_mpi=$2
command -v mpirun > /dev/null || { echo "SKIP: mpirun not found: install openmpi-bin (scripts/setup.sh does)"; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/ttql-campaign-mpi-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
status=0
fail() { echo "FAIL: $*"; status=1; }
mpi() { mpirun --allow-run-as-root --oversubscribe "$@"; }
cat > demo.json <<'JSON'
{"format": "ttql-campaign/1", "name": "demo", "generate": {"states": [5, 8], "actions": [2], "differ": ["r", "P"], "distance": ["0.05"], "seed": "1..3"}, "options": ["--no-rates"]}
JSON
"$tool" campaign demo.json --out local -q > /dev/null || fail "local run: exit $?"
for n in 1 2 3; do
  mpi -n "$n" "$tool" campaign demo.json --out "ranks$n" > "ranks$n.out" 2> "ranks$n.err" || fail "mpirun -n $n: exit $?: $(cat "ranks$n.err")"
  diff -r local "ranks$n" > /dev/null || fail "mpirun -n $n differs from a local run"
  if [[ $have_mpi == ON ]]; then
    grep -q "to run on $n MPI ranks" "ranks$n.err" || fail "mpirun -n $n: not run over $n ranks: $(cat "ranks$n.err")"
    [[ $(grep -c '^campaign: ' "ranks$n.out") == 1 ]] || fail "mpirun -n $n: not one final line on stdout"
  else
    grep -q "built without MPI" "ranks$n.err" || fail "mpirun -n $n: a build without MPI does not say so"
  fi
done
if [[ $have_mpi == ON ]]; then
  # Rank 1 killed mid-way, then the rest of the job: the finished tasks stay, the rerun ends
  # with the same bytes and does not redo them.
  sed 's/"1..3"/"1..6"/' demo.json > longer.json
  "$tool" campaign longer.json --out longer-local -q > /dev/null || fail "longer local run"
  setsid mpirun --allow-run-as-root --oversubscribe -n 2 "$tool" campaign longer.json --out killed > /dev/null 2> killed.err &
  launcher=$!
  for _ in $(seq 1 500); do [[ $(grep -c '(rank 1)' killed.err) -ge 3 ]] && break; sleep 0.02; done
  for p in $(pgrep -P "$launcher"); do
    tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && kill -KILL "$p"
  done
  # The node goes down with it: the launcher, rank 0 and the task processes too.
  sleep 0.1
  kill -KILL -- -"$launcher" 2> /dev/null
  wait "$launcher" 2> /dev/null
  [[ ! -e killed/campaign-summary.json ]] || echo "note: the campaign finished before rank 1 was killed"
  mpi -n 2 "$tool" campaign longer.json --out killed > /dev/null 2> resumed.err || fail "resume after a killed rank: exit $?"
  done_before=$(sed -n 's/.* \([0-9]*\) done already.*/\1/p' resumed.err)
  echo "resumed with $done_before of 24 tasks done"
  ((done_before >= 3 && done_before < 24)) || fail "the resumed run redid finished tasks: $(head -3 resumed.err)"
  diff -r longer-local killed > /dev/null || fail "after a killed rank and a resume the bytes differ"
fi
# Refused options under mpirun: exit 2 from rank 0 with the place in the spec, nothing written.
echo '{"format": "ttql-campaign/1", "name": "bad", "generate": {"states": [3], "actions": [2]}, "options": ["--vi-width", "abc"]}' > bad.json
mpi -n 2 "$tool" campaign bad.json --out bad > /dev/null 2> bad.err
rc=$?
((rc != 0)) && grep -q "bad.json: at /options: the main job refuses them" bad.err || fail "refused options under mpirun (exit $rc): $(cat bad.err)"
[[ ! -e bad ]] || fail "refused options under mpirun left a directory"
exit $status
