#!/usr/bin/env bash
# The main job: install what is missing, build, then run the standard suite
# (comparisons/scenes/) with the reference, the fast path, POV-Ray and Mesa (OpenGL, llvmpipe
# and softpipe): compare, time and gate
# it, and write the reports into ./out/run/ (report.html, report.md, errors.md, summary.json,
# junit.xml).
# The gate is the one CI runs (.ci/run): on a clean build it passes.
# Exit code: that of `shadeproof run` (0 gate passed, 1 a gate failed, 2 bad input, 3 a
# required backend unavailable). Extra arguments go to `shadeproof run`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${SHADEPROOF_BUILD_DIR:-$root/build}"
out="${SHADEPROOF_OUT:-$root/out/run}"
bash "$root/scripts/build.sh"
status=0
"$build/shadeproof" run --suite "$root/comparisons/scenes" --out "$out" \
  --backends reference,fast,povray,mesa "$@" || status=$?
echo "main: report in $out/report.html (summary: $out/report.md)"
exit $status
