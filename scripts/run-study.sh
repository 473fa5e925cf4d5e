#!/usr/bin/env bash
# The README's main job: install what is missing, build, and run the grid study (Fig. 6) on its
# default scenario with every core. Results go to out/grid_cup (or $1); a study interrupted there
# resumes where it stopped; delete the directory to start over.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
out="${1:-$root/out/grid_cup}"
RG_BUILD_TARGETS=reflexgrasp "$root/scripts/build.sh"
cd "$root"
"$build/reflexgrasp" grid --scenario scenarios/grid_cup.yaml --jobs "$(nproc)" --out "$out"
