#!/usr/bin/env bash
# ctest cluster_slurm_trials: starts a single-node Slurm on localhost under a
# scratch directory (munged with its own key and socket, slurmctld and slurmd on
# free ports, no systemd), runs scripts/slurm/submit.sh --wait with 3 shards of
# a 3-trial run, and checks that the merged outputs equal a single-process run
# of the same trials (compare_runs.py). Stops everything it started.
#   slurm_trials_test.sh VMNAV_TRIALS MEMORY WORKDIR SLURM_SCRIPTS PYTHON
set -euo pipefail
trials_bin="$1"; memory="$2"; work="$3"; scripts="$4"; python="$5"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ -d "$memory" ] || { echo "no memory $memory: run the fixture closed_loop_teach_perspective first" >&2; exit 1; }
if [ "$(id -u)" -ne 0 ]; then echo "SKIP: slurmd needs root" >&2; exit 77; fi
rm -rf "$work"; mkdir -p "$work"
# munged refuses a socket directory that is not executable by all or writable by
# others: the scratch directory lives under /tmp (sticky) with mode 755.
scratch="$(mktemp -d /tmp/vmnav-slurm.XXXXXX)"
chmod 755 "$scratch"
mkdir -p "$scratch"/{munge,state,spool,log}
chmod 755 "$scratch/munge"
export SLURM_CONF="$scratch/slurm.conf"
cleanup() {
  scontrol shutdown > /dev/null 2>&1 || true
  for f in slurmctld.pid slurmd.pid; do
    if [ -f "$scratch/$f" ]; then
      pid=$(cat "$scratch/$f"); for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2> /dev/null || true
    fi
  done
  munged --stop --socket="$scratch/munge/munge.socket" > /dev/null 2>&1 || true
  if [ "${keep_logs:-0}" = 1 ]; then cp -r "$scratch/log" "$work/slurm_daemon_logs" 2> /dev/null || true; fi
  rm -rf "$scratch"
}
trap 'keep_logs=1; cleanup' ERR
trap cleanup EXIT
free_port() { "$python" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port); d_port=$(free_port)
while [ "$d_port" = "$ctld_port" ]; do d_port=$(free_port); done

mungekey -c -k "$scratch/munge/munge.key" > /dev/null 2>&1 || \
  dd if=/dev/urandom of="$scratch/munge/munge.key" bs=1 count=1024 status=none
chmod 600 "$scratch/munge/munge.key"
munged --key-file="$scratch/munge/munge.key" --socket="$scratch/munge/munge.socket" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/log/munged.log" --seed-file="$scratch/munge/munged.seed"
user="$(id -un)"
cat > "$SLURM_CONF" <<CONF
ClusterName=vmnavtest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$scratch/munge/munge.socket
SlurmUser=$user
SlurmdUser=$user
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=localhost CPUs=$(nproc) State=UNKNOWN
PartitionName=vmnav Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
t0=$(date +%s.%N)
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 100); do
  sinfo -h -o %t 2> /dev/null | grep -q idle && break
  sleep 0.1
done
sinfo -h -o %t | grep -q idle || { echo "the Slurm node did not come up" >&2; sinfo >&2 || true; exit 1; }
echo "[figures] single-node Slurm idle after $("$python" -c "import time; print(round(time.time() - $t0, 2))") s"

args=(--memory "$memory" --trials 3 --seed 7 --max-route-keys 10)
echo "single-process run" >&2
"$trials_bin" "${args[@]}" --jobs 2 --out "$work/single" > "$work/single.stdout" 2> "$work/single.stderr"
echo "the same trials as 3 Slurm array tasks and a merge" >&2
t1=$(date +%s.%N)
VMNAV_TRIALS_BIN="$trials_bin" "$scripts/submit.sh" --wait "$work/cluster" 3 "${args[@]}"
echo "[figures] shards and merge through Slurm: $("$python" -c "import time; print(round(time.time() - $t1, 1))") s"
for k in 0 1 2; do echo "--- shard $k log"; cat "$work/cluster/slurm/shard_$k.log"; done
echo "--- merge log"; cat "$work/cluster/slurm/merge.log"
"$python" "$here/compare_runs.py" "$work/single" "$work/cluster/merged"
