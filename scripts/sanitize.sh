#!/usr/bin/env bash
# Runs tests under the sanitizers, each build in a directory of its own (CMakePresets.json):
#
#   asan-ubsan  AddressSanitizer + UndefinedBehaviorSanitizer (GCC, the Release build's code):
#               the model's loaders (model_tests), every input reader through the fuzz corpora
#               (fuzz_replay_tests), the fast path on every Highway target with its agreement
#               with the reference on every standard scene (fast_tests), and the reference
#               renderer (render_tests)
#   tsan        ThreadSanitizer: the threaded renderers (the reference's and the fast path's
#               determinism tests: standard scenes with 1, 2 and 8 threads). Not in CI: with
#               Debian's oneTBB, which is not built for TSan, it reports every task hand-off
#               (tests/sanitize/tsan.supp says why no suppression can tell those apart)
#
#   bash scripts/sanitize.sh [asan-ubsan] [tsan]     (default: asan-ubsan)
#
# Any sanitizer report stops the test binary (-fno-sanitize-recover=all, halt_on_error) and
# fails the script. The renderers' libraries are built as they are shipped; only the tests
# listed here are built (a cold build: ccache holds Release objects only).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
presets=("$@")
[ "${#presets[@]}" -gt 0 ] || presets=(asan-ubsan)

build_dir() { echo "$root/build-$1" | sed 's/build-asan-ubsan/build-asan/'; }

run() {  # binary [gtest filter]
  echo "sanitize: $(basename "$1") ${2:+(--gtest_filter=$2)}"
  "$1" --gtest_brief=1 ${2:+--gtest_filter="$2"}
}

for preset in "${presets[@]}"; do
  build=$(build_dir "$preset")
  cmake --preset "$preset" -S "$root" >/dev/null
  case "$preset" in
    asan-ubsan)
      cmake --build "$build" -j2 --target model_tests fuzz_replay_tests fuzz_seeds fast_tests \
        render_tests
      export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
      export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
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
      echo "sanitize: unknown preset '$preset' (asan-ubsan, tsan)" >&2
      exit 2
      ;;
  esac
done
echo "sanitize: ${presets[*]}: no report"
