#!/usr/bin/env bash
# Campaign paths a careless user gives: a name or --out that starts with '-' (each task's
# arguments must not read as options), and a merge or run into a directory inside a campaign
# (refused: a resume there would replace a task directory whole).
# Usage: campaign_paths.sh TTQL_CERTIFY TTQL_CHECK (ttql-gen-pair beside TTQL_CERTIFY)
set -uo pipefail
tool=$1 check=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
status=0
fail() { echo "FAIL: $*"; status=1; }
spec='{"format": "ttql-campaign/1", "name": "-rf", "generate": {"states": [5], "actions": [2], "differ": ["r"], "distance": ["0.05"], "seed": "1..2"}, "options": ["--no-rates"]}'
printf '%s\n' "$spec" >s.json
"$tool" campaign s.json --out=-dd -q >/dev/null 2>err || fail "--out=-dd: exit $? ($(head -c 300 err))"
"$check" campaign ./-dd >/dev/null 2>&1 || fail "the campaign in ./-dd does not verify"
"$tool" campaign s.json -q >/dev/null 2>err || fail "name -rf, default --out: exit $? ($(head -c 300 err))"
[[ -f ./-rf-campaign/campaign-summary.json ]] || fail "name -rf: no ./-rf-campaign/campaign-summary.json"
before=$(find ./-dd -type f | sort | xargs sha256sum)
for out in ./-dd/tasks/x ./-dd/pairs/m; do
  if "$tool" campaign merge "$out" ./-dd -q >/dev/null 2>err; then fail "merge into $out accepted"; fi
  grep -q "is inside the campaign directory" err || fail "merge into $out: $(head -c 300 err)"
  if "$tool" campaign s.json --out "$out" -q >/dev/null 2>err; then fail "run into $out accepted"; fi
done
[[ $(find ./-dd -type f | sort | xargs sha256sum) == "$before" ]] || fail "./-dd changed"
# Options with values (the check of the spec's options once wrote a --rates-n value into freed
# memory: a crash), run and verified.
sed 's/"--no-rates"/"--rates-n", "1,5"/; s/"-rf"/"rn"/' s.json >rn.json
"$tool" campaign rn.json --out rn -q >/dev/null 2>err || fail "--rates-n 1,5 in options: exit $? ($(head -c 300 err))"
"$check" campaign rn >/dev/null 2>&1 || fail "the --rates-n campaign does not verify"
# srun -n N without an MPI plugin: every task but 0 leaves, writing nothing.
SLURM_PROCID=1 "$tool" campaign s.json --out srun-task >/dev/null 2>err || fail "SLURM_PROCID=1: exit $?"
grep -q "srun task 1 without an MPI rank" err || fail "SLURM_PROCID=1: $(head -c 300 err)"
[[ ! -e srun-task ]] || fail "SLURM_PROCID=1 wrote srun-task"
((status == 0)) && echo "ok: dash names and outputs work; nested outputs are refused"
exit $status
