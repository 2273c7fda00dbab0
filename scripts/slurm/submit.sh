#!/usr/bin/env bash
# Submits a vmnav-trials run to a Slurm cluster as N shards (a job array, one
# task per shard) and a merge that runs when every shard has succeeded
# (docs/trials.md, "Shards and clusters"). The merged outputs, identical to a
# single run of the same trials (timings aside), land in OUT/merged.
#   scripts/slurm/submit.sh [--wait] OUT N [vmnav-trials arguments]
#   e.g. scripts/slurm/submit.sh /shared/runs/cata_s2 10 --memory /shared/mem_cata --trials 50 --seed 2
# Each task runs its trials on --cpus-per-task CPUs (VMNAV_CPUS_PER_TASK,
# default 1); every task should hold several trials, since the scheduler adds
# about half a second per task. OUT and the memory must be on a file system
# every node sees.
#   --wait                 return when the merge has ended, with its exit code
#   VMNAV_TRIALS_BIN       the vmnav-trials binary (default: build/apps/trials/vmnav-trials
#                          of this checkout, else vmnav-trials on PATH)
#   VMNAV_SBATCH_ARGS      extra sbatch arguments for every job (partition, time limit...)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
wait_flag=()
if [ "${1:-}" = "--wait" ]; then wait_flag=(--wait); shift; fi
out="${1:?usage: submit.sh [--wait] OUT N [vmnav-trials arguments]}"
count="${2:?usage: submit.sh [--wait] OUT N [vmnav-trials arguments]}"
shift 2
case "$count" in ''|*[!0-9]*) echo "submit.sh: N must be a positive integer, got '$count'" >&2; exit 2 ;; esac
[ "$count" -ge 1 ] || { echo "submit.sh: N must be >= 1, got '$count'" >&2; exit 2; }
if [ -z "${VMNAV_TRIALS_BIN:-}" ]; then
  if [ -x "$here/../../build/apps/trials/vmnav-trials" ]; then
    VMNAV_TRIALS_BIN="$(cd "$here/../../build/apps/trials" && pwd)/vmnav-trials"
  else
    VMNAV_TRIALS_BIN="$(command -v vmnav-trials || true)"
  fi
fi
[ -x "${VMNAV_TRIALS_BIN:-}" ] || { echo "submit.sh: vmnav-trials not found (set VMNAV_TRIALS_BIN)" >&2; exit 2; }
export VMNAV_TRIALS_BIN
mkdir -p "$out/slurm"
out="$(cd "$out" && pwd)"
# shellcheck disable=SC2086
extra=(${VMNAV_SBATCH_ARGS:-})
array_id=$(sbatch --parsable "${extra[@]}" --array="0-$((count - 1))" --cpus-per-task="${VMNAV_CPUS_PER_TASK:-1}" \
  --output="$out/slurm/shard_%a.log" "$here/trials.sbatch" "$out" "$count" "$@")
array_id="${array_id%%;*}"
echo "submit.sh: shards: job array $array_id (0-$((count - 1))), logs in $out/slurm/" >&2
merge_id=$(sbatch --parsable "${extra[@]}" "${wait_flag[@]}" --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --output="$out/slurm/merge.log" "$here/merge.sbatch" "$out" "$count")
echo "submit.sh: merge: job ${merge_id%%;*} after the array; outputs in $out/merged" >&2
