#!/usr/bin/env bash
# Speed figures and goals of reflexgrasp (issue 7): builds Release into build-bench/, runs the
# benchmarks in bench/, Debian's mujoco-testspeed on the composed model, a callgrind profile of
# one trial and (unless --no-study) the full 12.5 mm grid study once, then writes
# bench/RESULTS.md: machine, commit, every figure and the goals reached or not, followed by
# bench/speed_notes.md (the hand-written reading of the figures and what was changed for speed).
#
#   scripts/bench.sh [--no-study] [--no-fresh] [extra cmake args, e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache]
#   (--no-fresh: skip the fresh clone's scripts/run-study.sh, about 5 min)
#   scripts/bench.sh --report-only   # rewrite RESULTS.md from the last run's raw outputs
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BENCH_BUILD_DIR:-$root/build-bench}"
work="$build/bench-results"
study=1
fresh=1
measure=1
while [ $# -gt 0 ]; do
  case "$1" in
    --no-study) study=0 && shift ;;
    --no-fresh) fresh=0 && shift ;;
    --report-only) measure=0 && shift ;;
    *) break ;;
  esac
done
cd "$root"

# builds, runs everything and leaves the raw outputs in $work
measure_all() {
  RG_BUILD_DIR="$build" RG_BUILD_TYPE=Release scripts/build.sh -DRG_BUILD_TESTS=OFF "$@"
  rm -rf "$work"
  mkdir -p "$work"
  cut -d' ' -f1-3 /proc/loadavg >"$work/load_start"
  git rev-parse --short HEAD >"$work/commit"
  git diff --quiet HEAD -- src hw CMakeLists.txt bench/CMakeLists.txt 'bench/*.cc' ||
    echo "(with uncommitted changes)" >>"$work/commit"
  date -u '+%Y-%m-%d %H:%M UTC' >"$work/date"

  bench() {  # name, args...: JSON to $work/name.json, console to $work/name.txt
    local name="$1"
    shift
    echo "bench.sh: $name" >&2
    "$build/bench/$name" --benchmark_out="$work/$name.json" --benchmark_out_format=json "$@" \
      >"$work/$name.txt"
  }
  bench controller_update_bench --benchmark_min_time=2
  bench backend_step_bench --benchmark_min_time=2
  bench grid_bench --benchmark_min_time=0.5
  bench study_throughput_bench --benchmark_min_time=0.001 --benchmark_repetitions=2 \
    --benchmark_report_aggregates_only=true

  # Debian's mujoco-testspeed on the composed model (cup on the table, robot at qpos0)
  echo "bench.sh: mujoco-testspeed" >&2
  "$build/reflexgrasp" info --scenario scenarios/grid_cup.yaml --save-xml "$work/composed.xml" \
    >/dev/null
  mujoco-testspeed "$work/composed.xml" 5000 1 0.01 >"$work/testspeed.txt"

  # callgrind: one full-controller trial at the nominal location (instruction counts)
  echo "bench.sh: callgrind" >&2
  valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" "$build/reflexgrasp" run \
    --scenario scenarios/grid_cup.yaml --set controller.kind=full >/dev/null 2>"$work/callgrind.log"
  callgrind_annotate --inclusive=yes --threshold=100 "$work/callgrind.out" >"$work/callgrind.txt" \
    2>/dev/null

  # the full study once, exhaustive and adaptive; each with the load average before it
  if [ "$study" = 1 ]; then
    TIMEFORMAT="%R %U %S"
    echo "bench.sh: the full grid study (12.5 mm, 3 controllers, --jobs 2)" >&2
    cut -d' ' -f1 /proc/loadavg >"$work/study.load"
    { time "$build/reflexgrasp" grid --scenario scenarios/grid_cup.yaml --jobs 2 \
      --out "$work/study" --quiet >"$work/study.txt"; } 2>"$work/study.time"
    echo "bench.sh: the same study, --adaptive" >&2
    cut -d' ' -f1 /proc/loadavg >"$work/adaptive.load"
    { time "$build/reflexgrasp" grid --scenario scenarios/grid_cup.yaml --jobs 2 --adaptive \
      --out "$work/adaptive" --quiet >"$work/adaptive.txt"; } 2>"$work/adaptive.time"
  fi
  # a new user's first run: a fresh clone of this commit (packages installed), the README's
  # main command to its printed table
  if [ "$fresh" = 1 ]; then
    echo "bench.sh: scripts/run-study.sh in a fresh clone" >&2
    rm -rf "$work/fresh"
    git clone -q "$root" "$work/fresh"
    cut -d' ' -f1 /proc/loadavg >"$work/fresh.load"
    { time (cd "$work/fresh" && scripts/run-study.sh >"$work/fresh.txt" 2>&1); } \
      2>"$work/fresh.time"
  fi
  cut -d' ' -f1-3 /proc/loadavg >"$work/load_end"
}
if [ "$measure" = 1 ]; then measure_all "$@"; fi

# jq helpers: a counter of the benchmark named exactly $1 (for repetitions: the mean aggregate)
counter() { jq -r --arg n "$1" --arg c "$2" \
  '[.benchmarks[] | select(.run_name == $n and (.aggregate_name // "mean") == "mean")][0][$c]' \
  "$work/$3.json"; }
fmt() { printf "%.${2:-0}f" "$1"; }

# --- the raw outputs -> figures ---
load_start="$(cat "$work/load_start")"
load_end="$(cat "$work/load_end")"
commit="$(tr '\n' ' ' <"$work/commit")"
ts_ms="$(awk -F: '/Time per step/ {gsub(/[ ms]/, "", $2); print $2}' "$work/testspeed.txt")"
ts_contacts="$(awk -F: '/Contacts per step/ {gsub(/ /, "", $2); print $2}' "$work/testspeed.txt")"
# inclusive instructions of the function whose symbol matches $1 (first match)
ir() { awk -v f="$1" 'index($0, f) && /\(/ {gsub(",", "", $1); print $1; exit}' \
  "$work/callgrind.txt"; }
ir_total="$(awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1; exit}' "$work/callgrind.txt")"
ir_trial="$(ir 'rg::GraspTrialRunner::run(')"
ir_step="$(($(ir ':mj_step1 ') + $(ir ':mj_step2 ')))"
study_line="(not run: --no-study)"
memory_line=""
study_wall=""
study_cpu=""
if [ -f "$work/study.txt" ]; then
  study=1
  study_line="$(grep '^speed:' "$work/study.txt")"
  memory_line="$(grep '^memory:' "$work/study.txt")"
  study_wall="$(tail -1 "$work/study.time" | awk '{print $1}')"
  study_cpu="$(tail -1 "$work/study.time" | awk '{print $2 + $3}')"
else
  study=0
fi

adaptive_wall="" adaptive_cpu="" adaptive_trials="" study_trials="" adaptive_same="not compared"
if [ -f "$work/adaptive.txt" ] && [ -f "$work/study.txt" ]; then
  adaptive_wall="$(tail -1 "$work/adaptive.time" | awk '{print $1}')"
  adaptive_cpu="$(tail -1 "$work/adaptive.time" | awk '{print $2 + $3}')"
  adaptive_trials="$(($(wc -l <"$work/adaptive/trials.csv") - 1))"
  study_trials="$(($(wc -l <"$work/study/trials.csv") - 1))"
  areas() { jq -c '[.controllers | to_entries[] | [.key, .value.area_mm2]]' "$1/summary.json"; }
  adaptive_same="differ ($(areas "$work/adaptive") against $(areas "$work/study"))"
  [ "$(areas "$work/adaptive")" = "$(areas "$work/study")" ] && adaptive_same=identical
fi
fresh_wall="" fresh_cpu=""
if [ -f "$work/fresh.time" ]; then
  fresh_wall="$(tail -1 "$work/fresh.time" | awk '{print $1}')"
  fresh_cpu="$(tail -1 "$work/fresh.time" | awk '{print $2 + $3}')"
fi
# simulated seconds per wall second of one grasp trial on one core (full controller, nominal)
trial_rate="$(jq -r '[.benchmarks[] | select(.run_name | startswith("BM_GraspTrial/2/0/1"))][0].sim_s_per_wall_s' \
  "$work/grid_bench.json")"

cu_b_med="$(counter BM_ControllerUpdate/0/manual_time median_ns controller_update_bench)"
cu_b_p99="$(counter BM_ControllerUpdate/0/manual_time p99_ns controller_update_bench)"
cu_b_alloc="$(counter BM_ControllerUpdate/0/manual_time allocs_per_call controller_update_bench)"
cu_f_med="$(counter BM_ControllerUpdate/2/manual_time median_ns controller_update_bench)"
cu_f_p99="$(counter BM_ControllerUpdate/2/manual_time p99_ns controller_update_bench)"
cu_f_alloc="$(counter BM_ControllerUpdate/2/manual_time allocs_per_call controller_update_bench)"
step_row() {  # scene index -> markdown row
  local n="BM_HarnessVsRawStep/$1/manual_time" b=backend_step_bench
  printf "%s | %s | %s | %s | %s | %s | %s" \
    "$(fmt "$(counter "$n" harness_cpu_ns_per_step $b)")" \
    "$(fmt "$(counter "$n" raw_cpu_ns_per_step $b)")" \
    "$(fmt "$(counter "$n" overhead_ratio $b)" 3)" \
    "$(fmt "$(counter "$n" harness_wall_ns_per_step $b)")" \
    "$(fmt "$(counter "$n" raw_wall_ns_per_step $b)")" \
    "$(fmt "$(counter "$n" contacts $b)")" "$(fmt "$(counter "$n" steps_per_iter $b)")"
}
ratio_0="$(counter BM_HarnessVsRawStep/0/manual_time overhead_ratio backend_step_bench)"
ratio_1="$(counter BM_HarnessVsRawStep/1/manual_time overhead_ratio backend_step_bench)"
ratio_max="$(awk -v a="$ratio_0" -v b="$ratio_1" 'BEGIN {print (a > b ? a : b)}')"
ratio_ir="$(awk -v t="$ir_trial" -v s="$ir_step" 'BEGIN {printf "%.3f", t / s}')"
tp() { counter "BM_GridStudy/$1/manual_time" "$2" study_throughput_bench; }
tp1="$(tp 1 trials_per_s)"
tp2="$(tp 2 trials_per_s)"
efficiency="$(awk -v a="$tp1" -v b="$tp2" 'BEGIN {printf "%.1f", 100 * b / (2 * a)}')"
cpu_eff="$(awk -v a="$(tp 1 cpu_s_per_trial)" -v b="$(tp 2 cpu_s_per_trial)" \
  'BEGIN {printf "%.1f", 100 * a / b}')"

goal() { awk -v v="$1" -v lim="$2" -v dir="$3" \
  'BEGIN {ok = (dir == "le") ? (v <= lim) : (v >= lim); print ok ? "**reached**" : "not reached"}'; }
cu_worst_p99="$(awk -v a="$cu_b_p99" -v b="$cu_f_p99" 'BEGIN {print (a > b ? a : b)}')"

pct() { awk -v a="$1" -v t="$2" 'BEGIN {printf "%.1f", 100 * a / t}'; }
profile_row() {  # label, symbol
  local n
  n="$(ir "$2")"
  if [ -n "$n" ]; then
    printf "| %s | %.0f | %s %% |\n" "$1" "$(awk -v n="$n" 'BEGIN {print n / 1e6}')" \
      "$(pct "$n" "$ir_total")"
  fi
}

{
  echo "# Benchmarks and speed goals"
  echo
  echo "Written by \`scripts/bench.sh\` on $(cat "$work/date"); raw outputs in"
  echo "\`build-bench/bench-results/\`. Re-run it to refresh this file."
  echo
  echo "## Machine and build"
  echo
  echo "| | |"
  echo "|---|---|"
  echo "| CPU | $(lscpu | sed -n 's/^Model name: *//p' | head -1) |"
  echo "| cores | $(nproc) |"
  echo "| RAM | $(awk '/MemTotal/ {printf "%.1f GB", $2 / 1048576}' /proc/meminfo) |"
  echo "| kernel | $(uname -sr) |"
  echo "| compiler | $("$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")" --version | head -1) |"
  echo "| MuJoCo | $(dpkg-query -W -f='${Version}' libmujoco-dev) (Debian) |"
  echo "| build | Release (\`build-bench/\`) |"
  echo "| commit | $commit |"
  echo "| load average (1, 5, 15 min) | at start $load_start; at end $load_end |"
  echo
  echo "A load average near or above the core count means other work shared the machine while"
  echo "this ran: wall-clock figures (trials/s, the study's time, parallel efficiency) are then"
  echo "pessimistic. CPU-time figures and callgrind's instruction counts are not affected by"
  echo "sharing, so both are given where they matter."
  echo
  echo "## Goals"
  echo
  echo "| goal | figure | load | |"
  echo "|---|---|---|---|"
  echo "| controller update <= 5 us | p99 $(fmt "$cu_worst_p99") ns (worst of baseline and full) | | $(goal "$cu_worst_p99" 5000 le) |"
  echo "| harness step <= 1.05x a raw mj_step of the same state | $(fmt "$ratio_max" 3)x (CPU time, worst scene); $ratio_ir x in instructions | | $(goal "$ratio_max" 1.05 le) |"
  echo "| simulated s per wall s per core >= 40 in a grasp trial | $(fmt "$trial_rate" 1) (\`grid_bench\`, full controller at the nominal location, one core) | | $(goal "$trial_rate" 40 ge) |"
  echo "| parallel efficiency >= 85 % on 2 jobs | $efficiency % (wall); CPU per trial 1 job / 2 jobs: $cpu_eff % | | $(goal "$efficiency" 85 ge) |"
  if [ "$study" = 1 ]; then
    echo "| exhaustive 12.5 mm study <= 60 s wall on 2 cores | $(fmt "$study_wall" 1) s wall, $(fmt "$study_cpu" 1) CPU s | $(cat "$work/study.load") | $(goal "$study_wall" 60 le) |"
    echo "| \`--adaptive\` <= 20 s with identical areas | $(fmt "$adaptive_wall" 1) s wall, $(fmt "$adaptive_cpu" 1) CPU s; $adaptive_trials of $study_trials trials; areas $adaptive_same | $(cat "$work/adaptive.load") | $(if [ "$adaptive_same" = identical ]; then goal "$adaptive_wall" 20 le; else echo "not reached"; fi) |"
  else
    echo "| exhaustive 12.5 mm study <= 60 s wall on 2 cores | not measured (--no-study) | | |"
  fi
  if [ -f "$work/fresh.time" ]; then
    echo "| \`scripts/run-study.sh\` on a fresh clone (packages installed) <= 4 min to the table | $(fmt "$fresh_wall" 1) s wall, $(fmt "$fresh_cpu" 1) CPU s (build of the CLI and the study) | $(cat "$work/fresh.load") | $(goal "$fresh_wall" 240 le) |"
  else
    echo "| \`scripts/run-study.sh\` on a fresh clone <= 4 min | not measured (--no-fresh) | | |"
  fi
  echo
  echo "Load: the 1-minute load average just before that figure's run (2 cores: near 2 or above"
  echo "means other work shared them). CPU s = user + system of the whole process tree."
  echo
  echo "## Controller update (\`bench/controller_update_bench.cc\`)"
  echo
  echo "Every tick of a simulated trial at the nominal location replayed into a fresh controller,"
  echo "each call timed on its own (wall clock); heap allocations counted by a replaced operator new."
  echo
  echo "| controller | median [ns] | p99 [ns] | allocations per call |"
  echo "|---|---|---|---|"
  echo "| baseline | $(fmt "$cu_b_med") | $(fmt "$cu_b_p99") | $cu_b_alloc |"
  echo "| full | $(fmt "$cu_f_med") | $(fmt "$cu_f_p99") | $cu_f_alloc |"
  echo
  echo "## Harness step vs raw mj_step (\`bench/backend_step_bench.cc\`)"
  echo
  echo "30 controller periods of \`SimBackend::write\` + \`read\` (PD, sensor synthesis, warning"
  echo "checks) against \`mj_step\` with the ctrl the harness applied, from the same snapshot of a"
  echo "full-controller trial; both follow the same trajectory (checked bit for bit). Medians per"
  echo "physics step; each iteration runs both, so load changes hit them alike."
  echo
  echo "| scene | harness CPU [ns/step] | raw CPU [ns/step] | ratio | harness wall | raw wall | contacts | steps |"
  echo "|---|---|---|---|---|---|---|---|"
  echo "| approach (arm moving, cup on the table) | $(step_row 0) |"
  echo "| transport (cup held in the fingers) | $(step_row 1) |"
  echo
  echo "Outside reference, Debian's \`mujoco-testspeed\` on the same composed model"
  echo "(\`reflexgrasp info --scenario scenarios/grid_cup.yaml --save-xml FILE\`; 5000 steps, 1 thread,"
  echo "ctrl noise 0.01): **$ts_ms ms per step**, $ts_contacts contacts per step. It starts from the"
  echo "model's qpos0 (arm joints at zero, unpowered, falling onto the table under the noise), not"
  echo "from a trial's state, so it is a reference for the model's cost, not the same scene."
  echo
  echo "## Throughput (\`bench/study_throughput_bench.cc\`, \`bench/grid_bench.cc\`)"
  echo
  echo "A coarse grid over the study's whole range (0.1 m: 12 cells x 3 controllers = 36 trials)"
  echo "through \`run_grid_study\`, mean of 2 runs:"
  echo
  echo "| jobs | trials/s | simulated s per wall s | CPU s per trial | peak memory [MB] |"
  echo "|---|---|---|---|---|"
  for j in 1 2; do
    echo "| $j | $(fmt "$(tp $j trials_per_s)" 2) | $(fmt "$(tp $j sim_s_per_wall_s)" 1) | $(fmt "$(tp $j cpu_s_per_trial)" 3) | $(fmt "$(tp $j peak_rss_mb)" 1) |"
  done
  echo
  echo "Parallel efficiency (trials/s at 2 jobs over twice those at 1 job): **$efficiency %**."
  echo "CPU seconds per trial at 1 job over those at 2 jobs: $cpu_eff % (100 % = the two workers"
  echo "do not slow each other down; what is left of the wall-clock loss is the machine's other load)."
  echo
  echo "One trial per controller (\`grid_bench\`, one core):"
  echo
  echo "| benchmark | ms per trial | trials/s | simulated s per wall s |"
  echo "|---|---|---|---|"
  jq -r '.benchmarks[] | "| \(.run_name) | \(.real_time | floor) | \(.trials_per_s * 100 | floor / 100) | \(.sim_s_per_wall_s * 10 | floor / 10) |"' \
    "$work/grid_bench.json"
  echo
  echo "(\`BM_GraspTrial/<controller 0 baseline, 1 partial, 2 full>/<x offset mm>/<contact prefilter>\`;"
  echo "\`/2/0/0\` is the full controller's nominal trial with MuJoCo's own pair filter only, the same"
  echo "contacts through more narrowphase calls: the prefilter's saving in this run.)"
  echo
  echo "## The full study"
  echo
  echo "\`reflexgrasp grid --scenario scenarios/grid_cup.yaml --jobs 2 --out DIR\`, from an empty DIR:"
  echo
  echo '```'
  echo "$study_line"
  [ -n "$memory_line" ] && echo "$memory_line"
  [ -n "$study_wall" ] && echo "wall $study_wall s, user + system CPU $study_cpu s"
  echo '```'
  if [ -n "$adaptive_wall" ]; then
    echo
    echo "The same study with \`--adaptive\` (each success set grown from the nominal cell, README"
    echo "\"Speed\"): $adaptive_trials of $study_trials trials, areas $adaptive_same:"
    echo
    echo '```'
    grep '^adaptive:' "$work/adaptive.txt" || true
    grep '^speed:' "$work/adaptive.txt" || true
    echo "wall $adaptive_wall s, user + system CPU $adaptive_cpu s"
    echo '```'
  fi
  echo
  echo "## Where the time goes (callgrind)"
  echo
  echo "\`valgrind --tool=callgrind reflexgrasp run --scenario scenarios/grid_cup.yaml --set"
  echo "controller.kind=full\`: one full-controller trial at the nominal location, model build"
  echo "included. Inclusive instructions, $(awk -v n="$ir_total" 'BEGIN {printf "%.0f", n / 1e6}') M in total:"
  echo
  echo "| function | instructions [M] | share |"
  echo "|---|---|---|"
  profile_row "trial loop (GraspTrialRunner::run)" 'rg::GraspTrialRunner::run('
  profile_row "SimBackend::write" 'rg::SimBackend::write('
  profile_row "mj_step1 (position, velocity)" ':mj_step1 '
  profile_row "- mj_fwdPosition" ':mj_fwdPosition '
  profile_row "-- mj_collision" ':mj_collision '
  profile_row "-- mj_makeConstraint" ':mj_makeConstraint '
  profile_row "-- mj_kinematics" ':mj_kinematics '
  profile_row "-- mj_crb (inertia)" ':mj_crb '
  profile_row "- mj_fwdVelocity" ':mj_fwdVelocity '
  profile_row "mj_step2 (actuation, acceleration, solver, integrator)" ':mj_step2 '
  profile_row "- mj_fwdConstraint (solver)" ':mj_fwdConstraint '
  profile_row "- mj_Euler" ':mj_Euler '
  profile_row "libccd MPR (cylinder contacts)" ':ccdMPRPenetration '
  profile_row "sensor synthesis (SimBackend::sample_sensors)" 'rg::SimBackend::sample_sensors('
  profile_row "GraspController::update" 'rg::GraspController::update('
  profile_row "SimBackend::reset (twice per trial)" 'rg::SimBackend::reset('
  profile_row "SimBackend::read" 'rg::SimBackend::read('
  profile_row "build_model (once per process)" 'rg::build_model(rg::Scenario const&)'
  echo
  echo "Everything in the trial loop outside mj_step1/mj_step2 (sensor synthesis, PD, the"
  echo "controller, per-trial set-up, outcome checks) costs $(awk -v t="$ir_trial" -v s="$ir_step" 'BEGIN {printf "%.1f", 100 * (t - s) / s}') % on top of the physics."
  echo "\`build-bench/bench-results/callgrind.txt\` has the whole table."
  echo
  cat "$root/bench/speed_notes.md"
} >"$root/bench/RESULTS.md.new"
mv "$root/bench/RESULTS.md.new" "$root/bench/RESULTS.md"
echo "bench.sh: wrote bench/RESULTS.md" >&2
