#!/usr/bin/env bash
# Format every C++ source in the repo with the project's .clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -co --exclude-standard -- '*.h' '*.cc' | xargs -r clang-format -i
