#!/usr/bin/env bash
# The adaptive sweep against the exhaustive one (issue 17): for the default grid scenario and
# variations of the object, runs `grid` and `grid --adaptive` into OUT/<name>/{exhaustive,
# adaptive}, and prints per controller both areas, the cells each ran, and the islands: successes
# of the exhaustive sweep the adaptive one never ran (not 8-connected to the nominal cell's set).
#
#   scripts/adaptive-check.sh OUT [JOBS] [STEP]     # STEP defaults to the scenario's 0.0125
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/adaptive-check.sh OUT [JOBS] [STEP]}"
jobs="${2:-2}"
step="${3:-0.0125}"
cli="${RG_CLI:-$root/build/reflexgrasp}"
scenario="$root/scenarios/grid_cup.yaml"
mkdir -p "$out"
# name | overrides (the object variations of docs/grid-study.md's sensitivity table)
variants=(
  "default|"
  "size_0.9|object.scale=0.9"
  "size_1.15|object.scale=1.15"
  "mass_0.3kg|object.mass=0.3"
  "friction_0.4|object.friction=0.4"
  "can|object.kind=can"
  "apple|object.kind=apple"
)
area() { jq -r --arg c "$2" '.controllers[$c].area_mm2' "$1/summary.json"; }
ran() { jq -r --arg c "$2" '.controllers[$c].trials' "$1/summary.json"; }
printf "%-14s %-9s %12s %12s %6s %6s %8s  %s\n" variant controller exhaustive adaptive ran_e \
  ran_a islands same
for v in "${variants[@]}"; do
  name="${v%%|*}"
  mkdir -p "$out/$name"
  sets=(--set "grid.step=$step")
  [ -n "${v#*|}" ] && sets+=(--set "${v#*|}")
  for mode in exhaustive adaptive; do
    flag=()
    [ "$mode" = adaptive ] && flag=(--adaptive)
    dir="$out/$name/$mode"
    TIMEFORMAT="%R %U %S"
    { time "$cli" grid --scenario "$scenario" "${sets[@]}" --jobs "$jobs" --out "$dir" --quiet \
      "${flag[@]}" >"$dir.txt"; } 2>"$dir.time"
  done
  for c in baseline partial full; do
    e="$out/$name/exhaustive" a="$out/$name/adaptive"
    # successes of the exhaustive sweep at cells the adaptive sweep did not run
    islands="$(awk -F, -v c="$c" 'FNR == 1 { next } NR == FNR { if ($1 == c) seen[$3","$4] = 1; next }
      $1 == c && $7 == 1 && !(($3","$4) in seen) { n++ } END { print n + 0 }' \
      "$a/trials.csv" "$e/trials.csv")"
    ae="$(area "$e" "$c")" aa="$(area "$a" "$c")"
    same=no
    [ "$ae" = "$aa" ] && same=yes
    printf "%-14s %-9s %12s %12s %6s %6s %8s  %s\n" "$name" "$c" "$ae" "$aa" "$(ran "$e" "$c")" \
      "$(ran "$a" "$c")" "$islands" "$same"
  done
  printf "%-14s wall/CPU s: exhaustive %s, adaptive %s (load %s)\n" "$name" \
    "$(awk '{printf "%.1f/%.1f", $1, $2 + $3}' "$out/$name/exhaustive.time")" \
    "$(awk '{printf "%.1f/%.1f", $1, $2 + $3}' "$out/$name/adaptive.time")" \
    "$(cut -d' ' -f1 /proc/loadavg)"
done
