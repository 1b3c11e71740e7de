# Warning and optimisation flags as INTERFACE targets: a target opts in by linking them.

# GCC 12.2 (Debian 12) at -O2 and above: SLP vectorisation drops the rounding in
# `(double)(float)x` when two neighbouring doubles are rounded that way, returning x itself
# (0.1 stays 0.1 instead of 0.10000000149011612). Rounding to float32 is what this project
# measures, so SLP vectorisation is off for every target; explicit SIMD (Highway) is unaffected.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()

add_library(shadeproof_warnings INTERFACE)
add_library(shadeproof::warnings ALIAS shadeproof_warnings)
target_compile_options(shadeproof_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)

# The oracle: strict IEEE semantics. Never -ffast-math, and no contraction of a*b+c into an
# fma the source did not write (every fma in reference/ is explicit).
add_library(shadeproof_opt_reference INTERFACE)
add_library(shadeproof::opt_reference ALIAS shadeproof_opt_reference)
target_compile_options(shadeproof_opt_reference INTERFACE
  $<$<CONFIG:Release>:-O2> -fno-fast-math -ffp-contract=off -fno-finite-math-only)

# The fast path: optimised, still IEEE (its accuracy is measured, so no -ffast-math either;
# Highway chooses instructions per target at run time).
add_library(shadeproof_opt_fast INTERFACE)
add_library(shadeproof::opt_fast ALIAS shadeproof_opt_fast)
target_compile_options(shadeproof_opt_fast INTERFACE
  $<$<CONFIG:Release>:-O3> -fno-fast-math -ffp-contract=off)
