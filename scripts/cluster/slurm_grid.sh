#!/usr/bin/env bash
# A grid study as a Slurm array job: one shard per task, joined by `reflexgrasp merge`.
#   sbatch --array=0-15 scripts/cluster/slurm_grid.sh scenarios/grid_cup.yaml out/grid_cup
# then, once every task has finished:
#   build/reflexgrasp merge out/grid_cup/shard_* --out out/grid_cup/merged
# A task that is killed resumes its shard when resubmitted (same command, same array index).
#SBATCH --job-name=reflexgrasp-grid
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
set -euo pipefail
scenario="${1:?usage: slurm_grid.sh SCENARIO OUT_DIR}"
out="${2:?usage: slurm_grid.sh SCENARIO OUT_DIR}"
root="${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}"
shards="${SLURM_ARRAY_TASK_COUNT:?run with sbatch --array=0-N}"
k="${SLURM_ARRAY_TASK_ID:?run with sbatch --array=0-N}"
cd "$root"
build/reflexgrasp grid --scenario "$scenario" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet \
  --shard "$k/$shards" --out "$out/shard_$k"
