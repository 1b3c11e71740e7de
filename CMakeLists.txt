cmake_minimum_required(VERSION 3.25)
project(shadeproof VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHADEPROOF_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SHADEPROOF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ShadeproofFlags)       # shadeproof::warnings, shadeproof::opt_reference, shadeproof::opt_fast
include(ShadeproofSanitizers)  # SHADEPROOF_SANITIZE, SHADEPROOF_BUILD_FUZZERS
include(ShadeproofDependencies)
include(GNUInstallDirs)

add_subdirectory(reference)
add_subdirectory(fast)
add_subdirectory(comparisons)

include(ShadeproofInstall)  # cmake --install: headers, libraries, the CMake and pkg-config packages

if(SHADEPROOF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
