#!/usr/bin/env bash
# Install every Debian package reflexgrasp needs. Idempotent: installs only what is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libmujoco-dev libmujoco-samples     # MuJoCo 2.2.2 and its viewer (mujoco-simulate)
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  jq valgrind                         # bench.sh, robustness.sh: JSON; bench.sh: callgrind
  libosmesa6-dev libcairo2-dev libpng-dev ffmpeg
  libglfw3-dev xvfb                   # reflexgrasp view: its window; its test (a virtual X server)
  libnlopt-cxx-dev                    # reflexgrasp tune: BOBYQA / CRS2
  clang-14 libclang-rt-14-dev         # libFuzzer and the sanitizers (scripts/fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "install-deps: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
