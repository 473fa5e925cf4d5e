#!/usr/bin/env bash
# Build the libFuzzer targets of test/fuzz/ (clang-14, ASan + UBSan, into build-fuzz/) and run each
# for a bounded time on its committed corpus: scripts/fuzz.sh [seconds-per-target] (default 60).
# New interesting inputs go to a scratch directory, not into the repo; a crash, hang, leak or
# sanitizer report stops with its input in build-fuzz/artifacts/ (add it to the corpus once fixed).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-60}"
targets=(${RG_FUZZ_TARGETS:-scenario mit_motor gripper udp_framing})

"$root/scripts/install-deps.sh"
# CI builds with -Werror; elsewhere the build dir's own setting stays (a developer's -DRG_WERROR=ON
# is not switched off, and the whole tree rebuilt, by the next script that builds)
werror=()
[ "${CI:-}" = "true" ] && werror=(-DRG_WERROR=ON)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRG_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++-14 "${werror[@]}" "${@:2}" >/dev/null
cmake --build "$build" -j"$(nproc)"

mkdir -p "$build/artifacts"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  mkdir -p "$scratch/$t"
  log="$build/artifacts/$t.log"
  # -timeout: one input taking over 5 s is a hang; -rss_limit_mb: an input ballooning memory
  if "$build/${t}_fuzz" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=1024 -max_len=4096 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" \
      "$scratch/$t" "$root/test/fuzz/corpus/$t" >"$log" 2>&1; then
    execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")"
    found="$(ls "$scratch/$t" | wc -l)"
    echo "fuzz: $t: $execs executions in ${seconds} s, no crash ($found new corpus inputs)"
  else
    status=1
    echo "fuzz: $t: FAILED, see $log; the input is in $build/artifacts/" >&2
    grep -E "ERROR|SUMMARY|fuzz property|Test unit written" "$log" | head -20 >&2 || true
  fi
done
exit $status
