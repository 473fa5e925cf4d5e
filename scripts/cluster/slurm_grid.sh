#!/usr/bin/env bash
# A grid study as a Slurm array job: one shard per task, joined by `reflexgrasp merge`. Submit
# from the checkout's root (or set RG_ROOT), which every node sees at the same path:
#   sbatch --array=0-15 scripts/cluster/slurm_grid.sh scenarios/grid_cup.yaml out/grid_cup
#   sbatch --array=0-3 scripts/cluster/slurm_grid.sh scenarios/grid_cup.yaml out/g25 --set grid.step=0.025
# then, once every task has finished (or submit with --wait):
#   build/reflexgrasp merge out/grid_cup/shard_* --out out/grid_cup/merged
# Arguments after OUT_DIR go to `reflexgrasp grid` (--set k=v, --controllers ...). A task that
# is killed resumes its shard when resubmitted (same command, same array index).
# scripts/cluster/test-slurm-local.sh runs this on a one-node Slurm on this machine.
#SBATCH --job-name=reflexgrasp-grid
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
set -euo pipefail
scenario="${1:?usage: slurm_grid.sh SCENARIO OUT_DIR [grid options]}"
out="${2:?usage: slurm_grid.sh SCENARIO OUT_DIR [grid options]}"
shift 2
# sbatch runs a copy of this script from slurmd's spool directory: $0 does not lead to the
# checkout, the submission directory does
root="${RG_ROOT:-${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}}"
shards="${SLURM_ARRAY_TASK_COUNT:?run with sbatch --array=0-N}"
# shards are 0..N-1 whatever the array's first index (--array=1-16 is as good as 0-15); an
# array with gaps or a step (0,2,7 or 0-15:2) would leave trials out: refused
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))
if [ $((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1)) -ne "$shards" ]; then
  echo "slurm_grid.sh: --array must be a range without gaps or step (e.g. --array=0-15)" >&2
  exit 2
fi
cli="${RG_CLI:-$root/build/reflexgrasp}"  # RG_CLI: another build of the same checkout
if [ ! -x "$cli" ]; then
  echo "slurm_grid.sh: no $cli; fix: sbatch from the checkout's root (or set RG_ROOT) after scripts/build.sh" >&2
  exit 2
fi
cd "$root"
"$cli" grid --scenario "$scenario" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet \
  --shard "$k/$shards" --out "$out/shard_$k" "$@"
