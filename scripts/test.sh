#!/usr/bin/env bash
# The README's test command: install what is missing, build, run every test; then the fuzz
# targets for a bounded time (build-fuzz/) and the whole suite again under AddressSanitizer +
# UBSan (build-asan/).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
asan="${RG_ASAN_BUILD_DIR:-$root/build-asan}"
"$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"

# ~15 s per target: catches what a change breaks; scripts/fuzz.sh 600 is the longer hunt
"$root/scripts/fuzz.sh" "${RG_FUZZ_SECONDS:-15}"

# the benchmarks are left out: they time code, and bench_smoke runs them in build/ already.
# -O1 without -g keeps the build short (function names in reports; add -g for lines). No
# -Werror here: GCC 12 under the sanitizers warns falsely inside libstdc++ (std::regex
# maybe-uninitialized); warnings are enforced by the build above.
RG_BUILD_DIR="$asan" RG_BUILD_TYPE=Release "$root/scripts/build.sh" -DRG_SANITIZE=ON \
  -DRG_BUILD_BENCH=OFF -DRG_WERROR=OFF -DCMAKE_CXX_FLAGS_RELEASE=-O1 -DCMAKE_C_FLAGS_RELEASE=-O1
# halt on the first report; test/sanitizer/lsan.supp says what is suppressed and why
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/test/sanitizer/lsan.supp:print_suppressions=0"
ctest --test-dir "$asan" --output-on-failure -j"$(nproc)"
