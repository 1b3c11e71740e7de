#!/usr/bin/env bash
# Fuzzes every input format shadeproof reads (tests/fuzz: scene.json, OBJ, OpenEXR, PNG, the
# gate file, a shard's summary.json) with libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer, for a fixed time per target. Fails on any crash, sanitizer
# report, leak, timeout (10 s for one input) or memory blow-up (2 GB), printing where the
# reproducer was saved.
#
#   bash scripts/fuzz.sh [SECONDS]     every target for SECONDS each (default 30; CI)
#
# Environment: SHADEPROOF_FUZZ_TARGETS (e.g. "obj png"), SHADEPROOF_FUZZ_JOBS (targets run at
# once, default 2), SHADEPROOF_FUZZ_BUILD_DIR (default build-fuzz). The corpus each target
# grows is kept in BUILD/fuzz-corpus/TARGET and is read again by the next run, so repeated
# runs (a long campaign: README.md, "Fuzzing") go deeper. The build is the CMake preset
# `fuzz` (clang++, CMakePresets.json).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds="${1:-30}"
build="${SHADEPROOF_FUZZ_BUILD_DIR:-$root/build-fuzz}"
read -r -a targets <<<"${SHADEPROOF_FUZZ_TARGETS:-scene_json obj exr png gate summary}"
jobs="${SHADEPROOF_FUZZ_JOBS:-2}"
fuzz="$root/tests/fuzz"

# shellcheck source=scripts/fuzz_build.sh
source "$root/scripts/fuzz_build.sh"
configure_fuzz_build "$build" "$root" fuzz
cmake --build "$build" -j2 --target fuzzers

# The seeds, then the corpora replayed as a test: a known defect fails here, named, before
# fuzzing (the folder is the one the CTest fixture fuzz_seeds writes).
seeds="$build/tests/fuzz/seeds"
rm -rf "$seeds"
"$build/tests/fuzz/fuzz_seeds" "$seeds"
mkdir -p "$seeds/gate" && cp "$root/comparisons/scenes/gate.json" "$seeds/gate/"
"$build/tests/fuzz/fuzz_replay_tests" --gtest_brief=1

# Seed corpora (read only) of each target, its regressions included; libFuzzer writes new
# inputs to the first folder it is given, the target's own corpus.
seed_dirs() {
  case "$1" in
    scene_json) echo "$root/comparisons/scenes $root/tests/model/data/good $root/tests/model/data/bad" ;;
    obj) echo "$root/comparisons/scenes/meshes $root/tests/model/data/obj" ;;
    exr | png | summary | gate) echo "$seeds/$1" ;;
  esac
  if [ -d "$fuzz/regressions/$1" ]; then echo "$fuzz/regressions/$1"; fi
}
dictionary() {
  case "$1" in
    scene_json | gate | summary) echo "-dict=$fuzz/dict/json.dict" ;;
    obj) echo "-dict=$fuzz/dict/obj.dict" ;;
  esac
}

# Runs one target; its exit status goes to BUILD/fuzz-TARGET.status (targets run in parallel).
run_target() {
  local target=$1 corpus="$build/fuzz-corpus/$1" artifacts="$build/fuzz-artifacts/$1" status=0
  mkdir -p "$corpus" "$artifacts"
  # shellcheck disable=SC2046  # the folder lists split into arguments
  (cd "$artifacts" && "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
     -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="$artifacts/" $(dictionary "$target") \
     "$corpus" $(seed_dirs "$target")) >"$build/fuzz-$target.log" 2>&1 ||
    status=$?
  echo "$status" >"$build/fuzz-$target.status"
}

for target in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_target "$target" &
done
wait

failed=()
for target in "${targets[@]}"; do
  log="$build/fuzz-$target.log"
  status=$(cat "$build/fuzz-$target.status")
  if [ "$status" -eq 0 ]; then
    echo "fuzz: $target: $(grep -Eo 'number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$') inputs, no defect"
  else
    failed+=("$target")
    echo "fuzz: $target FAILED (exit $status); log $log, reproducer in $build/fuzz-artifacts/$target/:" >&2
    grep -E '^==[0-9]+==ERROR|SUMMARY:|runtime error|terminate called|what\(\)|ALARM|out-of-memory|Test unit written' \
      "$log" | head -20 >&2 || true
  fi
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds} s each: no defect"
