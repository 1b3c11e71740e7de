# Every dependency is a Debian package, found installed (scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)                 # header-only: Multiprecision
find_package(OpenEXR 3 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2 REQUIRED CONFIG)
find_package(tinyobjloader REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(hwy REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
# Debian's interpreter, which has the Debian python3-* packages (matplotlib, jsonschema).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

find_library(QUADMATH_LIBRARY NAMES quadmath libquadmath.so.0
  PATHS /usr/lib/gcc/x86_64-linux-gnu/12 REQUIRED)

if(SHADEPROOF_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
  include(GoogleTest)
endif()
if(SHADEPROOF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
endif()
