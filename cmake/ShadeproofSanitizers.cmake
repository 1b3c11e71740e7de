# Sanitizer and fuzzing builds (CMakePresets.json: asan-ubsan, tsan, fuzz; scripts/sanitize.sh,
# scripts/fuzz.sh). Each lives in a build directory of its own: the flags apply to every
# target of that build, the Debian libraries it links stay uninstrumented.
#
# SHADEPROOF_SANITIZE: "address;undefined" or "thread" (GCC or Clang). A report stops the
# program (-fno-sanitize-recover=all), so a test that triggers one fails.
# SHADEPROOF_BUILD_FUZZERS: the libFuzzer targets of tests/fuzz under AddressSanitizer and
# UndefinedBehaviorSanitizer; needs Clang with libFuzzer (Debian: clang, libclang-rt-14-dev).
# SHADEPROOF_FUZZING is set when they can be built.
set(SHADEPROOF_SANITIZE "" CACHE STRING "Sanitizers for every target: address;undefined or thread")
option(SHADEPROOF_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (Clang only)" OFF)

# Highway targets left out of the build (HWY_DISABLED_TARGETS, for every file: the tests must
# see the targets the fast path has), e.g. "(HWY_AVX3|HWY_AVX3_DL|HWY_SSE4|HWY_SSSE3)" for a
# sanitizer build: the fast path's kernels are compiled once per target, the most expensive
# object of the project, and several times more so under AddressSanitizer.
set(SHADEPROOF_HWY_DISABLED_TARGETS "" CACHE STRING "Highway targets not compiled (HWY_DISABLED_TARGETS)")
if(SHADEPROOF_HWY_DISABLED_TARGETS)
  add_compile_definitions(HWY_DISABLED_TARGETS=${SHADEPROOF_HWY_DISABLED_TARGETS})
endif()

set(SHADEPROOF_FUZZING OFF)
if(SHADEPROOF_BUILD_FUZZERS)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
  check_cxx_source_compiles([[
    #include <cstddef>
    #include <cstdint>
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
  ]] SHADEPROOF_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(STATUS "Fuzz targets skipped: they need Clang (CMAKE_CXX_COMPILER=clang++), "
                   "this is ${CMAKE_CXX_COMPILER_ID}")
  elseif(NOT SHADEPROOF_HAVE_LIBFUZZER)
    message(STATUS "Fuzz targets skipped: ${CMAKE_CXX_COMPILER} cannot link "
                   "-fsanitize=fuzzer (install libclang-rt-14-dev)")
  else()
    set(SHADEPROOF_FUZZING ON)
    if(NOT SHADEPROOF_SANITIZE)
      set(SHADEPROOF_SANITIZE address undefined)
    endif()
    # Coverage feedback for libFuzzer from every target of the build; the fuzz executables
    # add libFuzzer's main (tests/fuzz/CMakeLists.txt).
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

if(SHADEPROOF_SANITIZE)
  list(JOIN SHADEPROOF_SANITIZE "," shadeproof_sanitizers)
  message(STATUS "Sanitizers: ${shadeproof_sanitizers}")
  # -g1: line tables, so that reports name source lines without a full debug build.
  add_compile_options(-fsanitize=${shadeproof_sanitizers} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${shadeproof_sanitizers})
endif()
