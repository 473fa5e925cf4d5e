#!/usr/bin/env bash
# A grid study split over machines with GNU parallel (one shard per slot), then merged.
#   scripts/cluster/parallel_grid.sh scenarios/grid_cup.yaml out/grid_cup 8 --sshloginfile hosts
# Every host needs the same checkout and build at the same path; without --sshloginfile the
# shards run on this machine.
set -euo pipefail
scenario="${1:?usage: parallel_grid.sh SCENARIO OUT_DIR SHARDS [parallel options]}"
out="${2:?}"
shards="${3:?}"
shift 3
root="$(cd "$(dirname "$0")/../.." && pwd)"
seq 0 $((shards - 1)) | parallel --halt now,fail=1 "$@" \
  "cd $root && build/reflexgrasp grid --scenario $scenario --quiet --shard {}/$shards --out $out/shard_{}"
"$root/build/reflexgrasp" merge "$out"/shard_* --out "$out/merged"
