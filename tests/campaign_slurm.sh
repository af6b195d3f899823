#!/usr/bin/env bash
# ttql-certify campaign under a real single-node Slurm (docs/campaign.md, "Slurm"), which this
# test starts itself in a private temp directory: munged on its own key and socket, slurmctld and
# slurmd on free ports with their state, spool and logs there (SLURM_CONF points the clients at
# it; no configuration, key, state or log file outside the temp directory). Then:
#   - `sbatch --array=0-2 --wait` runs `campaign --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`,
#     one directory per element; `campaign merge` gives the bytes of a local unsharded run, and
#     `ttql-check campaign` verifies the merged directory;
#   - `srun -n 1` (no MPI plugin: no rank in the environment) runs the campaign locally, same bytes;
#   - `srun --mpi=pmix -n 2` starts the ranks with PMIx (PMIX_RANK): the MPI engine runs the
#     campaign over 2 ranks (a build without MPI: rank 0 runs it locally and says so), same bytes.
# The daemons are stopped (and any job of this cluster cancelled) on every exit; each runs under
# `timeout 290`, so that even a test killed outright (CTest's TIMEOUT is 300) leaves none behind.
# Usage: campaign_slurm.sh TTQL_CERTIFY TTQL_CHECK HAVE_MPI(ON|OFF).
# Exit 77 (skipped) if Slurm or munge is absent or the test is not run as root (slurmd must be).
set -uo pipefail
tool=$(realpath "$1") check=$(realpath "$2") have_mpi=$3
for p in munged slurmctld slurmd sbatch srun sinfo scancel; do
  command -v "$p" > /dev/null || { echo "SKIP: $p not found: install slurm-wlm and munge (scripts/setup.sh does)"; exit 77; }
done
[[ $(id -u) -eq 0 ]] || { echo "SKIP: slurmd must run as root to start jobs; run this test as root"; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/ttql-campaign-slurm-XXXXXX")
pids=() slurm_up=0
stop() {
  ((slurm_up)) && scancel --quiet --full "--user=$(id -un)" 2> /dev/null
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill -TERM "${pids[i]}" 2> /dev/null; done
  for _ in $(seq 1 50); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2> /dev/null; done
  wait 2> /dev/null
  rm -rf "$work"
}
trap stop EXIT
trap 'exit 1' INT TERM
cd "$work" || exit 2
status=0
fail() { echo "FAIL: $*"; status=1; }
logs() { for f in "$work"/log/*; do echo "== $f"; tail -n 15 "$f"; done; }

# munge: a fresh key (in a private directory), its own socket (in a directory all may enter, as
# munged requires); Slurm is told the socket (AuthInfo).
chmod 755 "$work"
mkdir -m 700 munge log state spool tmp && mkdir -m 755 sock
head -c 1024 /dev/urandom > munge/munge.key && chmod 400 munge/munge.key
timeout 290 munged -F --key-file="$work/munge/munge.key" --socket="$work/sock/munge" --pid-file="$work/munge/pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" 2> log/munged.err &
pids+=($!)

# Two free ports (the kernel picks them) for slurmctld and slurmd.
read -r ctld_port d_port < <(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
host=$(hostname -s)
# Another such test at the same time (another build's suite) must not meet this one: PMIx's and
# Open MPI's temporary names hold the job id, so the ids start at a random place, and the jobs'
# temporary files go to this directory (TmpFS, TMPDIR).
first_job=$((RANDOM * 1000 + 1000))
export TMPDIR=$work/tmp
cat > slurm.conf <<EOF
ClusterName=ttqltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/sock/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
TmpFS=$work/tmp
FirstJobId=$first_job
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf
for _ in $(seq 1 50); do [[ -S sock/munge ]] && break; sleep 0.1; done
[[ -S sock/munge ]] || { echo "FAIL: munged did not start: $(cat log/munged.err)"; logs; exit 1; }
timeout 290 slurmctld -D -f "$SLURM_CONF" > log/slurmctld.out 2>&1 &
pids+=($!)
timeout 290 slurmd -D -f "$SLURM_CONF" > log/slurmd.out 2>&1 &
pids+=($!)
state=
for _ in $(seq 1 60); do
  state=$(sinfo -h -n "$host" -o %T 2> /dev/null)
  [[ $state == idle ]] && break
  sleep 0.5
done
slurm_up=1
[[ $state == idle ]] || { echo "FAIL: the Slurm node is not idle after 30 s (state '$state')"; logs; exit 1; }

cat > demo.json <<'JSON'
{"format": "ttql-campaign/1", "name": "demo", "generate": {"states": [5, 8], "actions": [2], "differ": ["r", "P"], "distance": ["0.05"], "seed": "1..3"}, "options": ["--no-rates"]}
JSON
"$tool" campaign demo.json --out local -q > /dev/null || fail "local run: exit $?"

# A job array of 3 elements, one shard each, then merged: the local run's bytes, and verified.
sbatch --wait --array=0-2 --chdir="$work" --output="$work/shard%a.out" --wrap \
  "'$tool' campaign demo.json --out shard\$SLURM_ARRAY_TASK_ID --shard \$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT" \
  > sbatch.out 2>&1 || { fail "sbatch --array: exit $?: $(cat sbatch.out)"; tail -n 5 shard*.out; }
for i in 0 1 2; do
  grep -q "shard $i/3" "shard$i.out" 2> /dev/null || fail "array element $i did not run shard $i/3: $(cat "shard$i.out" 2> /dev/null)"
  [[ -d shard$i/tasks && $(ls "shard$i/tasks" | wc -l) == 4 ]] || fail "array element $i did not write its 4 tasks"
done
"$tool" campaign merge merged shard0 shard1 shard2 > /dev/null 2> merge.err || fail "merge: exit $?: $(cat merge.err)"
diff -r local merged > /dev/null || fail "the job array's shards merged differ from a local run"
"$check" campaign merged > check.out 2>&1 || fail "ttql-check campaign on the merged shards: exit $?: $(cat check.out)"

# srun -n 1: a job step with no MPI plugin; the campaign runs locally.
srun -n 1 --chdir="$work" "$tool" campaign demo.json --out srun1 > srun1.out 2> srun1.err || fail "srun -n 1: exit $?: $(cat srun1.err)"
grep -q "not started by mpirun or srun\|built without MPI" srun1.err || fail "srun -n 1 did not run locally: $(cat srun1.err)"
diff -r local srun1 > /dev/null || fail "srun -n 1 differs from a local run"

# srun --mpi=pmix -n 2: the ranks start with PMIx, the same bytes again.
srun --mpi=pmix -n 2 --chdir="$work" "$tool" campaign demo.json --out srun2 > srun2.out 2> srun2.err || fail "srun --mpi=pmix -n 2: exit $?: $(cat srun2.err)"
if [[ $have_mpi == ON ]]; then
  grep -q "to run on 2 MPI ranks" srun2.err || fail "srun --mpi=pmix -n 2: not run over 2 ranks: $(cat srun2.err)"
  [[ $(grep -c '^campaign: ' srun2.out) == 1 ]] || fail "srun --mpi=pmix -n 2: not one final line on stdout"
else
  grep -q "built without MPI" srun2.err || fail "srun --mpi=pmix -n 2: a build without MPI does not say so"
fi
diff -r local srun2 > /dev/null || fail "srun --mpi=pmix -n 2 differs from a local run"

((status == 0)) || logs
exit "$status"
