#!/usr/bin/env bash
# docs/robustness.md's table: the grid study once without faults and once under each sensor
# fault (faults.* keys, one representative level each), run one after another, then a markdown
# table of the success areas (baseline / partial / full) written to OUT/robustness.md and printed.
#
#   scripts/robustness.sh [OUT] [STEP] [JOBS]      defaults: out/robustness 0.025 2
#
# Each study goes to OUT/<fault>; a study killed part-way resumes there, so rerunning the script
# only runs what is missing. The 25 mm CI grid takes about a minute per fault with 2 jobs.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
out="${1:-$root/out/robustness}"
step="${2:-0.025}"
jobs="${3:-2}"
"$root/scripts/build.sh"
cd "$root"
# shellcheck source=scripts/grid_row.sh
source "$root/scripts/grid_row.sh"

# name | what it is | the --set overrides
faults=(
  "none|no fault|"
  "tof_dropout|ToF dropout, 20 % of samples read max range|faults.tof_dropout=0.2"
  "tof_stuck_palm|palm ToF stuck from t = 0.5 s|faults.tof_stuck_channel=3 faults.tof_stuck_time=0.5"
  "tof_stuck_in_l|left inward ToF stuck from t = 0.5 s|faults.tof_stuck_channel=2 faults.tof_stuck_time=0.5"
  "tof_spikes|ToF spikes, 5 % of samples +-0.1 m|faults.tof_spike_prob=0.05 faults.tof_spike_size=0.1"
  "tof_latency|ToF latency +50 ms|faults.tof_extra_latency=0.05"
  "force_bias|fingertip force bias +0.5 N|faults.force_bias=0.5"
  "force_noise|fingertip force noise 0.5 N per component|faults.force_noise_std=0.5"
  "dead_tip|dead left fingertip sensor|faults.dead_tip=left"
)

table="$out/robustness.md"
mkdir -p "$out"
{
  echo "| fault | baseline [mm²] | partial [mm²] | full [mm²] | full: success/missed/knocked over/dropped/timeout/sim fault | peak grip force b/p/f [N] |"
  echo "|---|---|---|---|---|---|"
} >"$table.tmp"
for entry in "${faults[@]}"; do
  IFS='|' read -r name what sets <<<"$entry"
  echo "robustness: $name ($what)" >&2
  run_grid_row "$build" "$out" "$name" "$step" "$jobs" "$sets"
  outcomes=$(jq -r '.controllers.full.outcomes | [.success, .missed, .knocked_over, .dropped,
    .timeout, .sim_fault] | map(tostring) | join("/")' "$summary")
  force=$(jq -r '[.controllers[].peak_grip_force_max_n | . * 10 | round / 10 | tostring] | join("/")' \
    "$summary")
  echo "| $what | $(area baseline) | $(area partial) | $(area full) | $outcomes | $force |" \
    >>"$table.tmp"
done
mv "$table.tmp" "$table"
cat "$table"
