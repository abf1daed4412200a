#!/usr/bin/env bash
# The Slurm job array of docs/sweeps.md on a real scheduler: starts munge and a one-node
# Slurm cluster on this machine (slurmctld + slurmd, a minimal slurm.conf in a
# temporary folder), submits examples/slurm/sweep_array.sh (the script the
# docs/sweeps.md shows) as a 4-task array over a small sweep, waits for it (bounded),
# merges the shards and checks the merged results.csv equals a single-process
# sweep byte for byte; then stops the daemons. Slurm and munge come from
# scripts/setup/40-slurm.sh.
set -euo pipefail
cd "${DUALARM_ROOT:-$(dirname "$0")/../..}"
for tool in munged slurmctld slurmd sbatch squeue; do
    command -v "$tool" >/dev/null || { echo "missing: $tool (scripts/setup/40-slurm.sh installs slurm-wlm and munge)" >&2; exit 1; }
done
cargo build -q -p dualarm-cli
DUALARM="$PWD/target/debug/dualarm"
T=$(mktemp -d /tmp/dualarm-slurm.XXXXXX)
chmod 755 "$T"
PIDS=()
cleanup() {
    for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
    for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
    rm -rf "$T"
}
trap cleanup EXIT
fail() {
    echo "slurm test failed: $*" >&2
    for log in "$T"/*.log; do echo "--- $log" >&2; tail -n 20 "$log" >&2; done
    exit 1
}

# munge, with its own key and socket
mkdir -p "$T/munge" && chmod 700 "$T/munge"
mungekey -c -k "$T/munge/munge.key" -f 2>/dev/null || dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$T/munge/munge.key"
munged -F --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
    --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/seed" >"$T/munge.log" 2>&1 &
PIDS+=($!)

# a one-node cluster on localhost
NODE=$(hostname -s)
CPUS=$(nproc)
mkdir -p "$T/state" "$T/spool"
cat > "$T/slurm.conf" <<CONF
ClusterName=dualarm-test
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=test Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
for i in $(seq 50); do [ -S "$T/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$T/munge/munge.socket" ] || fail "munged did not start"
slurmctld -D -i -f "$SLURM_CONF" >"$T/slurmctld.out.log" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" >"$T/slurmd.out.log" 2>&1 &
PIDS+=($!)
for i in $(seq 100); do
    sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
    sleep 0.2
done
sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' || fail "the node did not come up: $(sinfo 2>&1 | tr '\n' ' ')"

# docs/sweeps.md's job array, small: 4 tasks of one CPU, one draw each
SAMPLES=4
start=$(date +%s)
( cd "$T" && DUALARM="$DUALARM" SAMPLES=$SAMPLES OUT="$T/shards" timeout 300 \
    sbatch --wait --array=1-4 --cpus-per-task=1 --output="$T/task-%a.log" "$OLDPWD/examples/slurm/sweep_array.sh" >"$T/sbatch.log" 2>&1 ) \
    || fail "the job array did not finish within 300 s or a task failed: $(cat "$T/sbatch.log")"
echo "slurm: 4 array tasks done in $(( $(date +%s) - start )) s"
"$DUALARM" merge "$T"/shards/* --out "$T/merged" --no-plots
"$DUALARM" sweep --random model.deviation='uniform(0,0.5)' --samples $SAMPLES --seed 7 --jobs 2 --out "$T/single" --no-plots >/dev/null 2>&1
cmp "$T/merged/results.csv" "$T/single/results.csv" || fail "the merged results.csv differs from the single-process sweep's"
rows=$(($(wc -l <"$T/merged/results.csv") - 1))
[ "$rows" = "$SAMPLES" ] || fail "merged results.csv has $rows rows, expected $SAMPLES"
echo "slurm: merged results.csv of 4 shards ($rows runs) equals the single-process sweep byte for byte"
