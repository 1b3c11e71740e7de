#!/usr/bin/env bash
# Runs tests under the sanitizers, each build in a directory of its own (CMakePresets.json):
#
#   loaders     (the default; CI) AddressSanitizer + UndefinedBehaviorSanitizer, Clang, in the
#               fuzzers' build (scripts/fuzz.sh, preset `fuzz`, whose model library it shares):
#               the model's loaders and input readers with their unit tests (model_tests), in
#               two shards at once. ~1 min to build after the fuzzers, ~1 min to run.
#   asan-ubsan  AddressSanitizer + UndefinedBehaviorSanitizer (GCC, the Release build's code):
#               the loaders (model_tests), every input reader through the fuzz corpora
#               (fuzz_replay_tests), the fast path on AVX2 and the portable fallback with its
#               agreement with the reference on every standard scene (fast_tests), and the
#               reference renderer (render_tests). Not in CI: the fast path's kernels
#               (fast/src/render.cc, one source compiled per Highway target) take more than 20
#               CPU-minutes to compile under GCC's ASan + UBSan at -O3 and more than 7 under
#               Clang's at -O1 (measured 2026-12-25), beyond CI's 30 minutes on 2 cores
#               together with the rest; run it before a release or after changing the fast
#               path's memory handling.
#   tsan        ThreadSanitizer: the threaded renderers (the reference's and the fast path's
#               determinism tests: standard scenes with 1, 2 and 8 threads). Not in CI: with
#               Debian's oneTBB, which is not built for TSan, it reports every task hand-off
#               (tests/sanitize/tsan.supp says why no suppression can tell those apart)
#
#   bash scripts/sanitize.sh [loaders] [asan-ubsan] [tsan]     (default: loaders)
#
# Any sanitizer report stops the test binary (-fno-sanitize-recover=all, halt_on_error) and
# fails the script. The renderers' libraries are built as they are shipped; only the tests
# listed here are built.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
presets=("$@")
[ "${#presets[@]}" -gt 0 ] || presets=(loaders)

build_dir() { echo "$root/build-$1" | sed 's/build-asan-ubsan/build-asan/'; }

run() {  # binary [gtest filter]
  echo "sanitize: $(basename "$1") ${2:+(--gtest_filter=$2)}"
  "$1" --gtest_brief=1 ${2:+--gtest_filter="$2"}
}

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

for preset in "${presets[@]}"; do
  case "$preset" in
    loaders)
      build="${SHADEPROOF_FUZZ_BUILD_DIR:-$root/build-fuzz}"
      # shellcheck source=scripts/fuzz_build.sh
      source "$root/scripts/fuzz_build.sh"
      configure_fuzz_build "$build" "$root" sanitize
      cmake --build "$build" -j2 --target model_tests
      echo "sanitize: model_tests (ASan + UBSan, two shards)"
      pids=()
      for shard in 0 1; do
        GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=$shard \
          "$build/tests/model/model_tests" --gtest_brief=1 >"$build/sanitize-model-$shard.log" 2>&1 &
        pids+=($!)
      done
      status=0
      for shard in 0 1; do
        if ! wait "${pids[$shard]}"; then
          status=1
          echo "sanitize: model_tests shard $shard failed:" >&2
          tail -n 60 "$build/sanitize-model-$shard.log" >&2
        fi
      done
      [ "$status" -eq 0 ] || exit 1
      continue
      ;;
  esac
  build=$(build_dir "$preset")
  cmake --preset "$preset" -S "$root" >/dev/null
  case "$preset" in
    asan-ubsan)
      cmake --build "$build" -j2 --target model_tests fuzz_replay_tests fuzz_seeds fast_tests \
        render_tests
      "$build/tests/fuzz/fuzz_seeds" "$build/tests/fuzz/seeds"
      run "$build/tests/model/model_tests"
      run "$build/tests/fuzz/fuzz_replay_tests"
      run "$build/tests/fast/fast_tests"
      run "$build/tests/render/render_tests"
      ;;
    tsan)
      cmake --build "$build" -j2 --target render_tests fast_tests
      export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitize/tsan.supp"
      run "$build/tests/render/render_tests" '*Determinism*'
      run "$build/tests/fast/fast_tests" '*Determinism*'
      ;;
    *)
      echo "sanitize: unknown preset '$preset' (loaders, asan-ubsan, tsan)" >&2
      exit 2
      ;;
  esac
done
echo "sanitize: ${presets[*]}: no report"
