#!/usr/bin/env bash
# Validates a `reflexgrasp tune` result on what it was not tuned on: the 12.5 mm grid, object
# variations (size, mass, friction, kind) and the clutter scene, the tuned values against the
# scenario's own (Table I), for the tuned controller. Writes OUT/validate.md (a markdown table)
# and prints it.
#
#   scripts/tune-validate.sh TUNE_DIR [OUT] [JOBS] [ROWS]
#     defaults: OUT = TUNE_DIR/validate, JOBS = 2, ROWS = all
#     ROWS: comma-separated row names (tuning,fine,scale_0.9,scale_1.15,mass_0.3,mu_0.6,mu_0.4,
#           can,apple,clutter) to run only some
#     RG_VALIDATE_CLUTTER_ATTEMPTS: attempts of the clutter row (default 117, Table II's)
#
# Each side is `reflexgrasp grid --scenario TUNE_DIR/tuned.yaml [--set k=v ...] --controllers C`;
# the Table I side also resets every tuned key to its start value (TUNE_DIR/tune.json). Every grid
# study goes to OUT/<row>_{tuned,table1} and resumes there.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
tune="${1:?usage: scripts/tune-validate.sh TUNE_DIR [OUT] [JOBS] [ROWS]}"
out="${2:-$tune/validate}"
jobs="${3:-2}"
only="${4:-}"
for f in tuned.yaml tune.json; do
  if [ ! -f "$tune/$f" ]; then
    echo "tune-validate: $tune/$f: missing; fix: give the --out directory of a finished tune" >&2
    exit 2
  fi
done
controller=$(jq -r .controller "$tune/tune.json")
step=$(jq -r '.tuning_step_mm / 1000' "$tune/tune.json")
mapfile -t reset < <(jq -r '.params[] | "\(.key)=\(.start)"' "$tune/tune.json")
mapfile -t best < <(jq -r '.params[] | "\(.key)=\(.best)"' "$tune/tune.json")

# name | what | the --set overrides of the row (both sides)
rows=(
  "tuning|the tuning grid (${step} m)|grid.step=$step"
  "fine|12.5 mm grid|grid.step=0.0125"
  "scale_0.9|cup 58.5 mm (scale 0.9)|grid.step=$step object.scale=0.9"
  "scale_1.15|cup 75 mm (scale 1.15)|grid.step=$step object.scale=1.15"
  "mass_0.3|cup 0.3 kg|grid.step=$step object.mass=0.3"
  "mu_0.6|cup-finger friction 0.6|grid.step=$step object.friction=0.6"
  "mu_0.4|cup-finger friction 0.4|grid.step=$step object.friction=0.4"
  "can|can|grid.step=$step object.kind=can"
  "apple|apple|grid.step=$step object.kind=apple"
)

run_side() {  # name side sets... -> prints the area
  local name="$1" side="$2"
  shift 2
  local args=()
  for s in "$@"; do args+=(--set "$s"); done
  "$build/reflexgrasp" grid --scenario "$tune/tuned.yaml" "${args[@]}" --controllers "$controller" \
    --jobs "$jobs" --out "$out/${name}_$side" >"$out/${name}_$side.log"
  jq -r ".controllers.$controller.area_mm2" "$out/${name}_$side/summary.json"
}

mkdir -p "$out"
table="$out/validate.md"
{
  echo "| $controller on | Table I [mm²] | tuned [mm²] | tuned vs Table I |"
  echo "|---|---|---|---|"
} >"$table.tmp"
for entry in "${rows[@]}"; do
  IFS='|' read -r name what sets <<<"$entry"
  if [ -n "$only" ] && [[ ",$only," != *",$name,"* ]]; then continue; fi
  echo "tune-validate: $name ($what)" >&2
  # shellcheck disable=SC2086
  tuned=$(run_side "$name" tuned $sets)
  # shellcheck disable=SC2086
  base=$(run_side "$name" table1 $sets "${reset[@]}")
  rel=$(jq -nr --argjson a "$tuned" --argjson b "$base" \
    'if $b > 0 then (($a / $b - 1) * 1000 | round / 10 | tostring) + " %" else "—" end')
  echo "| $what | $base | $tuned | $rel |" >>"$table.tmp"
done

# the clutter scene (Table II): the tuned keys set on the clutter scenario, success rate
clutter_side() {  # side sets... -> prints the success rate [%]
  local side="$1"
  shift
  local args=()
  for s in "$@"; do args+=(--set "$s"); done
  "$build/reflexgrasp" clutter --scenario "$root/scenarios/clutter_shelf.yaml" "${args[@]}" \
    --attempts "${RG_VALIDATE_CLUTTER_ATTEMPTS:-117}" --jobs "$jobs" --quiet \
    --out "$out/clutter_$side" >"$out/clutter_$side.log"
  jq -r '.success_rate * 1000 | round / 10' "$out/clutter_$side/summary.json"
}
if [ -z "$only" ] || [[ ",$only," == *",clutter,"* ]]; then
  echo "tune-validate: clutter (the clutter scene)" >&2
  tuned=$(clutter_side tuned "${best[@]}")
  base=$(clutter_side table1 "${reset[@]}")
  rel=$(jq -nr --argjson a "$tuned" --argjson b "$base" '($a - $b) * 10 | round / 10 | tostring')
  echo "| clutter scene, success rate [%] | $base | $tuned | $rel points |" >>"$table.tmp"
fi
mv "$table.tmp" "$table"
cat "$table"
