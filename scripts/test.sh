#!/usr/bin/env bash
# The test command: install what is missing, build, run every test (CTest over GoogleTest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${SHADEPROOF_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
