#!/usr/bin/env bash
# The merge of a sharded vmnav-trials run (docs/trials.md, "Shards and
# clusters"): OUT/shard_0 .. OUT/shard_(N-1) -> OUT/merged, the outputs of a
# single run of the same trials. Submitted by scripts/slurm/submit.sh with a
# dependency on the array of shards (afterok).
#   sbatch merge.sbatch OUT N
# Environment: VMNAV_TRIALS_BIN, the vmnav-trials binary.
#SBATCH --job-name=vmnav-trials-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
out="${1:?usage: merge.sbatch OUT N}"
count="${2:?usage: merge.sbatch OUT N}"
bin="${VMNAV_TRIALS_BIN:-vmnav-trials}"
dirs=()
for ((k = 0; k < count; ++k)); do dirs+=("$out/shard_$k"); done
exec "$bin" merge "${dirs[@]}" --out "$out/merged"
