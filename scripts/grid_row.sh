# Sourced by the table scripts (robustness.sh, sensitivity.sh): one grid study of the table.
#   run_grid_row BUILD OUT NAME STEP JOBS "k=v k=v ..."   -> runs it into OUT/NAME (resumes
#   there), its log in OUT/NAME.log; then area CONTROLLER reads its summary's area.
run_grid_row() {
  local build="$1" out="$2" name="$3" step="$4" jobs="$5" sets="$6"
  local args=()
  for s in $sets; do args+=(--set "$s"); done
  "$build/reflexgrasp" grid --scenario scenarios/grid_cup.yaml --set grid.step="$step" \
    "${args[@]}" --jobs "$jobs" --out "$out/$name" >"$out/$name.log"
  summary="$out/$name/summary.json"
}
area() { jq -r ".controllers.$1.area_mm2" "$summary"; }
