#!/usr/bin/env bash
# Configure and build into build/ (or $RG_BUILD_DIR); every target unless RG_BUILD_TARGETS
# names some. Used by the README commands.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${RG_BUILD_TYPE:-Release}" \
  -DRG_WERROR="$werror" "$@" >/dev/null
# RG_BUILD_TARGETS (space-separated) builds only those: the main job needs just the CLI, not
# the test suite (a first run would otherwise compile every test before its first trial)
targets=()
if [ -n "${RG_BUILD_TARGETS:-}" ]; then
  read -r -a names <<<"$RG_BUILD_TARGETS"
  targets=(--target "${names[@]}")
fi
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
