#!/usr/bin/env bash
# Configure and build into build/ (or $RG_BUILD_DIR); every target unless RG_BUILD_TARGETS
# names some. Used by the README commands.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
# CI builds with -Werror; elsewhere the build dir's own setting stays (a developer's -DRG_WERROR=ON
# is not switched off, and the whole tree rebuilt, by the next script that builds)
werror=()
[ "${CI:-}" = "true" ] && werror=(-DRG_WERROR=ON)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${RG_BUILD_TYPE:-Release}" \
  "${werror[@]}" "$@" >/dev/null
# RG_BUILD_TARGETS (space-separated) builds only those: the main job needs just the CLI, not
# the test suite (a first run would otherwise compile every test before its first trial)
targets=()
if [ -n "${RG_BUILD_TARGETS:-}" ]; then
  read -r -a names <<<"$RG_BUILD_TARGETS"
  targets=(--target "${names[@]}")
fi
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
