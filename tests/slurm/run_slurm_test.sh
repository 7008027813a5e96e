#!/usr/bin/env bash
# A sweep through a real SLURM: starts munged, slurmctld and slurmd (Debian's munge and
# slurm-wlm) as a single-node cluster on localhost, all under one temp dir in /tmp; submits the
# tiny sweep (sweeps/tiny.toml) with `medea sweep --slurm`, waits for the job array to finish
# (bounded), collects it, and checks that the merged tables are byte-identical to the same sweep
# run locally. Every daemon it started is stopped on exit (trap). Needs root (the daemons run as
# root) and the packages from tools/install_deps.sh.
#   tests/slurm/run_slurm_test.sh PATH/TO/medea
# Facts this relies on (measured with Debian 12's slurm-wlm 22.05 and munge): no systemd or cgroups
# with proctrack/linuxproc and task/none; munged's socket dir 755 and its key/log/seed dirs 700;
# AuthInfo=socket=PATH for a custom socket; slurmd -N localhost as the node name is not the host
# name; no sacct without slurmdbd (squeue and a jobcomp/filetxt log instead);
# batch_sched_delay=0,sched_min_interval=0.
set -euo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
root=$(pwd)
readonly kWaitSeconds=180

for tool in munged mungekey slurmctld slurmd sbatch squeue; do
  if ! command -v "$tool" > /dev/null; then
    echo "slurm test: $tool not found; install the packages with tools/install_deps.sh" >&2
    exit 1
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm test: must run as root (it starts munged, slurmctld and slurmd)" >&2
  exit 1
fi

tmp=$(mktemp -d /tmp/medea-slurm-test.XXXXXX)
chmod 755 "$tmp"
pids=()
stop_daemons() {
  local status=$?
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
  done
  if [ "$status" -ne 0 ]; then
    echo "slurm test: failed; daemon logs follow" >&2
    for log in "$tmp"/munge/log/munged.log "$tmp"/slurmctld.log "$tmp"/slurmd.log; do
      [ -f "$log" ] && { echo "== $log" >&2; tail -20 "$log" >&2; }
    done
    ls "$tmp"/sweep/slurm 2> /dev/null | head >&2 || true
    cat "$tmp"/sweep/slurm/*.out 2> /dev/null | tail -20 >&2 || true
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM

# munge: its own key, socket, log and seed, in our temp dir.
mkdir -p "$tmp/munge/run" "$tmp/munge/etc" "$tmp/munge/log" "$tmp/munge/lib"
chmod 755 "$tmp/munge" "$tmp/munge/run"
chmod 700 "$tmp/munge/etc" "$tmp/munge/log" "$tmp/munge/lib"
mungekey --create --keyfile="$tmp/munge/etc/munge.key" --force
chmod 600 "$tmp/munge/etc/munge.key"
socket="$tmp/munge/run/munge.socket"
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/etc/munge.key" \
  --log-file="$tmp/munge/log/munged.log" --seed-file="$tmp/munge/lib/munged.seed" \
  --pid-file="$tmp/munge/run/munged.pid" > "$tmp/munge/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do [ -S "$socket" ] && break; sleep 0.05; done
[ -S "$socket" ] || { echo "slurm test: munged did not start" >&2; exit 1; }

# slurm: ports chosen from our pid, so that two tests on one machine do not collide.
ctld_port=$((20000 + ($$ % 5000) * 2))
slurmd_port=$((ctld_port + 1))
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF="$tmp/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=medeatest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
JobCompType=jobcomp/filetxt
JobCompLoc=$tmp/jobcomp.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i > "$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost > "$tmp/slurmd.out" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 1 100); do
  if sinfo -h -N -o '%T' 2> /dev/null | grep -qE '^(idle|mixed|allocated)'; then ready=1; break; fi
  sleep 0.1
done
[ "$ready" = 1 ] || { echo "slurm test: the node did not come up: $(sinfo -N 2>&1)" >&2; exit 1; }
echo "slurm test: munged, slurmctld and slurmd up (ports $ctld_port, $slurmd_port)"

# The same tiny sweep, locally and through SLURM (2 tasks for 4 runs: 2 runs per task).
"$medea" sweep sweeps/tiny.toml --out "$tmp/local" --jobs 2 > "$tmp/local.out"
"$medea" collect "$tmp/local" > /dev/null
"$medea" sweep sweeps/tiny.toml --out "$tmp/sweep" --slurm --tasks 2 --time 00:05:00 > "$tmp/submit.out"
cat "$tmp/submit.out"
job=$(sed -n 's/^submitted job \([0-9]*\):.*/\1/p' "$tmp/submit.out")
[ -n "$job" ] || { echo "slurm test: no job id in the submission's output" >&2; exit 1; }
[ "$(cat "$tmp/sweep/slurm/job_id")" = "$job" ] || { echo "slurm test: slurm/job_id is not $job" >&2; exit 1; }

deadline=$((SECONDS + kWaitSeconds))
while [ -n "$(squeue -h -j "$job" 2> /dev/null)" ]; do
  if [ "$SECONDS" -ge "$deadline" ]; then
    echo "slurm test: job $job still in the queue after $kWaitSeconds s:" >&2
    squeue -j "$job" >&2 || true
    scancel "$job" || true
    exit 1
  fi
  sleep 0.5
done
echo "slurm test: job $job left the queue"
# jobcomp/filetxt gives each array task its own JobId and names the array in ArrayJobId.
completed=$(grep -c "JobState=COMPLETED .*ArrayJobId=$job " "$tmp/jobcomp.log" || true)
[ "$completed" = 2 ] || { echo "slurm test: expected 2 completed tasks in the jobcomp log, got $completed" >&2; cat "$tmp/jobcomp.log" >&2; exit 1; }

"$medea" sweep status "$tmp/sweep" > "$tmp/status.out"
cat "$tmp/status.out"
grep -q "4 runs: 4 done, 0 running, 0 failed, 0 missing" "$tmp/status.out" ||
  { echo "slurm test: status does not say all 4 runs are done" >&2; exit 1; }
"$medea" collect "$tmp/sweep" > /dev/null
cmp "$tmp/local/table.csv" "$tmp/sweep/table.csv" ||
  { echo "slurm test: the merged table differs from the local sweep's" >&2; exit 1; }
cmp "$tmp/local/summary.csv" "$tmp/sweep/summary.csv" ||
  { echo "slurm test: the summary differs from the local sweep's" >&2; exit 1; }
echo "slurm test: passed (the job array's merged tables are identical to the local sweep's)"
