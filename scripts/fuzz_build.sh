# Sourced by scripts/fuzz.sh and scripts/sanitize.sh: configures the fuzzers' build (CMake
# preset `fuzz`: Clang, ASan + UBSan) in the directory $1 and stops the calling script with
# exit code 2, saying what to install, when Clang cannot link libFuzzer and its sanitizers.
#
#   configure_fuzz_build BUILD_DIR SOURCE_DIR WHO
configure_fuzz_build() {
  local build=$1 root=$2 who=$3
  cmake --preset fuzz -S "$root" -B "$build" >/dev/null
  if ! grep -q '^SHADEPROOF_HAVE_LIBFUZZER:INTERNAL=1' "$build/CMakeCache.txt"; then
    echo "$who: clang++ cannot link -fsanitize=fuzzer (scripts/install-deps.sh installs clang" \
         "and libclang-rt-14-dev)" >&2
    exit 2
  fi
}
