#!/usr/bin/env bash
# A CI job that gates on the grid study (docs/grid-study.md "Gating CI on a study"): the coarse 25 mm study of
# scenarios/grid_cup.yaml, judged against the summary.json kept in test/reference/. Exits 0 when
# no controller's area moved by more than TOLERANCE cells, 3 when one did (one line per
# controller says which), 2 for bad input. Writes OUT/junit.xml and OUT/summary.md for the CI
# system (a JUnit report, a job summary page); the study itself is in OUT/study.
#
#   scripts/ci-grid-gate.sh [OUT] [TOLERANCE] [JOBS]     defaults: out/ci-gate 1 2
#
# A change that moves an area on purpose replaces the reference with OUT/study/summary.json, in
# the same commit, and says why.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-out/ci-gate}"
tolerance="${2:-1}"
jobs="${3:-2}"
RG_BUILD_TARGETS=reflexgrasp "$root/scripts/build.sh"
cd "$root"  # the reports name the scenario, the reference and the figure relative to the repo
mkdir -p "$out"
rm -f "$out/junit.xml" "$out/summary.md"
exec "${RG_BUILD_DIR:-$root/build}/reflexgrasp" grid --scenario scenarios/grid_cup.yaml \
  --set grid.step=0.025 --jobs "$jobs" --out "$out/study" \
  --expect test/reference/grid_cup_25mm_summary.json --tolerance "$tolerance" \
  --junit "$out/junit.xml" --summary-md "$out/summary.md"
