#!/usr/bin/env bash
# scripts/slurm-sweep.sh on a real one-node Slurm that this test starts and stops itself:
# munged, slurmctld and slurmd with a private SLURM_CONF under a temporary directory (no file
# in /etc is read or written; the daemons are stopped by their pids). A small sweep through
# the array and the merge must give results.csv and results.json byte-identical to the
# direct sweep; then one task fails on purpose, the script's printed recovery command is
# followed, and the results must be identical again.
#   tests/slurm_test.sh SKIDPAD_BINARY      exit 0 pass, 77 skipped (the reason on stdout)
set -euo pipefail

skidpad=$(realpath "$1")
root=$(cd "$(dirname "$0")/.." && pwd)
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmd (CI runs as root)"
for d in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$d" >/dev/null || skip "$d not installed (scripts/install-deps installs slurmctld, slurmd, munge)"
done

# Under TMPDIR, unless that would make the daemons' unix socket paths (108 bytes at most)
# too long: then under /tmp, which every POSIX system has.
base=${TMPDIR:-/tmp}
[ ${#base} -le 48 ] || base=/tmp
tmp=$(mktemp -d "$base/skidpad-slurm.XXXXXX")
pids=()
cleanup() {
  local rc=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $rc -ne 0 ]; then
    for f in "$tmp"/*.log "$tmp"/*.err "$tmp"/study*/logs/*.log; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
wait_for() {  # wait_for SECONDS WHAT COMMAND...: until COMMAND succeeds
  local limit=$1 what=$2
  shift 2
  for _ in $(seq $((limit * 10))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  echo "FAILED: $what within $limit s" >&2
  return 1
}

# munge with its own key and socket.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" \
  --pid-file="$tmp/munged.pid" --seed-file="$tmp/munge.seed" --log-file="$tmp/munged.log" \
  2>"$tmp/munged.err" &
pids+=($!)
wait_for 10 "munged's socket" test -S "$tmp/munge.sock"

# A one-node cluster: this host, all its CPUs, no accounting, processes tracked by pid.
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=skidpad$$
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/affinity
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf
unset SBATCH_PARTITION SBATCH_TIMELIMIT SLURM_JOB_ID SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT
slurmctld -D -i -f "$SLURM_CONF" 2>"$tmp/slurmctld.err" &
pids+=($!)
slurmd -D -f "$SLURM_CONF" 2>"$tmp/slurmd.err" &
pids+=($!)
wait_for 30 "the node to be idle" sh -c "sinfo -h -o %T | grep -qx idle"
echo "[$SECONDS s] one-node Slurm up: $(sinfo -h -o '%P %D %c %T')"

# The sweep: 2 frictions x 2 controllers on the tight circle (mu_req = 0.205), the bisection
# in the merge.
sweep=("$root/scenarios/tight-circle.toml" --mu 0.1,0.5 --controller twisting,kanayama
       --mu-precision 0.1 --set simulation.duration=9)
"$skidpad" sweep "${sweep[@]}" --jobs 2 --out "$tmp/direct" >"$tmp/direct.out" 2>&1
echo "[$SECONDS s] the direct sweep done"

same_as_direct() {  # the merged files of $1 against the direct sweep's
  for f in results.csv results.json; do
    cmp "$tmp/direct/$f" "$1/merged/$f" || { echo "FAILED: $1/merged/$f differs" >&2; return 1; }
  done
  echo "[$SECONDS s] $1/merged: results.csv and results.json identical to the direct sweep"
}
merged() { test -f "$1/merged/results.json" && ! squeue -h | grep -q .; }

# 1. Straight through.
CPUS=1 SKIDPAD=$skidpad "$root/scripts/slurm-sweep.sh" 2 "$tmp/study" "${sweep[@]}" 2>&1 |
  tee "$tmp/submit.out"
wait_for 60 "the merge of study" merged "$tmp/study"
same_as_direct "$tmp/study"

# 2. Shard 2 cannot write its directory (a file stands in the way): its task fails and the
# merge is left waiting on a dependency that can never be satisfied.
mkdir -p "$tmp/study2"
echo "in the way" >"$tmp/study2/shard-2"
CPUS=1 SKIDPAD=$skidpad "$root/scripts/slurm-sweep.sh" 2 "$tmp/study2" "${sweep[@]}" 2>&1 |
  tee "$tmp/submit2.out"
# shellcheck disable=SC1091
source "$tmp/study2/slurm.env"
wait_for 60 "the array's tasks to end" sh -c "! squeue -h -j $ARRAY_JOB | grep -q ."
echo "[$SECONDS s] the array's tasks ended"
wait_for 30 "the merge to wait for ever" sh -c \
  "squeue -h -j $MERGE_JOB -o %r | grep -q DependencyNeverSatisfied"
test -f "$tmp/study2/shard-1/results.json"
test ! -d "$tmp/study2/shard-2"
# Fix the cause and follow the recovery command the script printed.
rm "$tmp/study2/shard-2"
recover=$(sed -n 's/^slurm-sweep: if a task fails: fix the cause, then: //p' "$tmp/submit2.out" | tail -1)
[ -n "$recover" ] || { echo "FAILED: the script printed no recovery command" >&2; exit 1; }
echo "following: $recover"
eval "$recover" 2>&1 | tee "$tmp/recover.out"
grep -q "shards not finished: 2" "$tmp/recover.out"
grep -q "cancelling merge job $MERGE_JOB" "$tmp/recover.out"
wait_for 60 "the merge of study2" merged "$tmp/study2"
same_as_direct "$tmp/study2"
[ "$(ls "$tmp/study2/logs" | grep -c '^shard-2-')" -eq 2 ]  # the failed task's log is kept

# 3. Bad arguments are refused before anything is submitted.
jobs_before=$(squeue -h | wc -l)
if CPUS=1 SKIDPAD=$skidpad "$root/scripts/slurm-sweep.sh" 2 "$tmp/study3" \
    "$root/scenarios/tight-circle.toml" --mu 0.1,0.5 --set simulation.duration=8 2>"$tmp/bad.err"; then
  echo "FAILED: a sweep with bad arguments was submitted" >&2
  exit 1
fi
grep -q "nothing submitted" "$tmp/bad.err"
grep -q "settle_time" "$tmp/bad.err"
[ "$(squeue -h | wc -l)" -eq "$jobs_before" ]
# And CPUS beyond any node's.
if CPUS=$((cpus + 1)) SKIDPAD=$skidpad "$root/scripts/slurm-sweep.sh" 2 "$tmp/study4" \
    "${sweep[@]}" 2>"$tmp/cpus.err"; then
  echo "FAILED: CPUS=$((cpus + 1)) was submitted to $cpus-CPU nodes" >&2
  exit 1
fi
grep -q "at most $cpus CPUs" "$tmp/cpus.err"
echo "[$SECONDS s] PASSED"
