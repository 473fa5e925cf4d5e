#!/usr/bin/env bash
# The README's main job: install what is missing, build, and run the default scenario.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
cd "$root"
"$build/reflexgrasp" run --scenario scenarios/table_cup.yaml "$@"
