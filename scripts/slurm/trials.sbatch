#!/usr/bin/env bash
# One array task of a sharded vmnav-trials run (docs/trials.md, "Shards and
# clusters"): task K of an array of N runs `vmnav-trials ... --shard K/N` into
# OUT/shard_K. Submitted by scripts/slurm/submit.sh, which also submits the
# merge (scripts/slurm/merge.sbatch) to run after every task has succeeded.
#   sbatch --array=0-(N-1) trials.sbatch OUT N [vmnav-trials arguments]
# Environment: VMNAV_TRIALS_BIN, the vmnav-trials binary (Slurm runs a copy of
# this script from its spool directory, so the binary cannot be found from it).
#SBATCH --job-name=vmnav-trials
#SBATCH --cpus-per-task=1
set -euo pipefail
out="${1:?usage: trials.sbatch OUT N [vmnav-trials arguments]}"
count="${2:?usage: trials.sbatch OUT N [vmnav-trials arguments]}"
shift 2
bin="${VMNAV_TRIALS_BIN:-vmnav-trials}"
task="${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task (sbatch --array)}"
jobs="${SLURM_CPUS_PER_TASK:-1}"
mkdir -p "$out"
exec "$bin" "$@" --jobs "$jobs" --shard "$task/$count" --out "$out/shard_$task"
