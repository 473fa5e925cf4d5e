#!/usr/bin/env bash
# Configure and build into build/ (or $RG_BUILD_DIR). Used by the README commands.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${RG_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${RG_BUILD_TYPE:-Release}" \
  -DRG_WERROR="$werror" "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
