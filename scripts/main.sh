#!/usr/bin/env bash
# The main job: install what is missing, build, and render the standard suite
# (comparisons/scenes/) with the reference renderer into ./out/reference/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="${SHADEPROOF_BUILD_DIR:-$root/build}"
out="${SHADEPROOF_OUT:-$root/out}"
bash "$root/scripts/build.sh"
mkdir -p "$out/reference"
status=0
for scene in "$root"/comparisons/scenes/*.json; do
  name=$(basename "$scene" .json)
  if ! "$build/shadeproof" render --backend reference "$scene" -o "$out/reference/$name.exr"; then
    echo "main: $name failed" >&2
    status=1
  fi
done
echo "main: reference images in $out/reference/"
exit $status
