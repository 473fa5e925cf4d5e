#!/usr/bin/env bash
# docs/grid-study.md's sensitivity table: the grid study at each unknown parameter's low and high
# plausible value (everything else at its default), one after another, then a markdown table of
# the three areas and their ordering, written to OUT/sensitivity.md and printed.
#
#   scripts/sensitivity.sh [OUT] [STEP] [JOBS]      defaults: out/sensitivity 0.025 2
#
# The unknowns are those of docs/grid-study.md "Parameters the paper leaves open" table; the last rows
# vary the object instead. Each study goes
# to OUT/<name>; a killed study resumes there. The 25 mm grid takes about a minute per row.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
out="${1:-$root/out/sensitivity}"
step="${2:-0.025}"
jobs="${3:-2}"
"$root/scripts/build.sh"
cd "$root"
# shellcheck source=scripts/grid_row.sh
source "$root/scripts/grid_row.sh"

# name | what it is | the --set overrides (empty: the defaults)
rows=(
  "default|defaults|"
  "surface_mu_lo|object-table friction 0.3|scene.surface_friction=0.3"
  "surface_mu_hi|object-table friction 0.5|scene.surface_friction=0.5"
  "finger_mu_lo|cup-finger friction 0.6|object.friction=0.6"
  "finger_mu_mid|cup-finger friction 0.8|object.friction=0.8"
  "depth_lo|nominal grasp depth 95 mm|task.grasp_depth=0.095"
  "depth_hi|nominal grasp depth 112 mm|task.grasp_depth=0.112"
  "approach_0.15|approach 0.15 m|task.approach_distance=0.15"
  "approach_0.20|approach 0.20 m|task.approach_distance=0.20"
  # (0.35 m puts the pre-grasp palm at x = 0.097 m, where the arm has no IK: not a row)
  "gap_0.135|reflex opening 0.135 m|pose.reflex_gap=0.135"
  "gap_0.16|reflex opening 0.16 m|pose.reflex_gap=0.16"
  "heading_demo|reflex distal links 0.5 rad outward (the demo's)|pose.reflex_heading=-0.5"
  "mass_0.03|cup mass 0.03 kg|object.mass=0.03"
  "tof_noise_0|no ToF noise|sensors.tof_noise_std=0"
  "squeeze_lo|squeeze force 5 N|grasp.squeeze_force=5"
  "squeeze_hi|squeeze force 10 N|grasp.squeeze_force=10"
  "table1_k10|field stiffnesses 10x Table I|reflex.k_out=200 reflex.k_fwd=300 reflex.k_in=120"
  # Table I's occlusion threshold (4 cm): the paper calls its thresholds experimentally tuned;
  # what an occluded tip costs the reflex controllers (docs/grid-study.md "Sensitivity")
  "occlude_0.02|occlusion trigger 2 cm (Table I 4 cm)|reflex.d_occlude=0.02"
  "occlude_off|no occlusion trigger (beta_occlude off)|reflex.d_occlude=0"
  # beyond the paper: a blocked hand steps sideways to what its forward ray saw; its set is
  # wider than the default grid, which widens to keep it bounded
  "reaim|beyond the paper: a blocked hand steps sideways (grasp.reaim_blocked)|grasp.reaim_blocked=true grid.y_range=[-0.2,0.2]"
  # variations of the object (not unknowns: other objects); the planner hands the baseline the
  # object's width, as the paper's does
  "scale_0.9|object: cup 58.5 mm (scale 0.9)|object.scale=0.9 pose.baseline_object_width=0.0585"
  "scale_1.15|object: cup 75 mm (scale 1.15)|object.scale=1.15 pose.baseline_object_width=0.07475"
  "mass_0.3|object: cup 0.3 kg|object.mass=0.3"
  "mu_0.4|object: cup-finger friction 0.4|object.friction=0.4"
  "can|object: can|object.kind=can pose.baseline_object_width=0.066"
  "apple|object: apple|object.kind=apple pose.baseline_object_width=0.08"
)

table="$out/sensitivity.md"
mkdir -p "$out"
{
  echo "| varied | baseline [mm²] | partial [mm²] | full [mm²] | partial/baseline | full/baseline | full/partial | order |"
  echo "|---|---|---|---|---|---|---|---|"
} >"$table.tmp"
for entry in "${rows[@]}"; do
  IFS='|' read -r name what sets <<<"$entry"
  echo "sensitivity: $name ($what)" >&2
  run_grid_row "$build" "$out" "$name" "$step" "$jobs" "$sets"
  b=$(area baseline) p=$(area partial) f=$(area full)
  rel() { jq -nr --argjson a "$1" --argjson b "$2" 'if $b > 0 then (($a / $b - 1) * 1000 | round / 10 | tostring) + " %" else "—" end'; }
  order=$(jq -nr --argjson b "$b" --argjson p "$p" --argjson f "$f" '
    [(if $f > $p then "full > partial" elif $f == $p then "full = partial" else "full < partial" end),
     (if $p > $b then "partial > baseline" elif $p == $b then "partial = baseline" else "partial < baseline" end)]
    | join(", ")')
  echo "| $what | $b | $p | $f | $(rel "$p" "$b") | $(rel "$f" "$b") | $(rel "$f" "$p") | $order |" >>"$table.tmp"
done
mv "$table.tmp" "$table"
cat "$table"
