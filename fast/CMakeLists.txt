# fast/: the optimised SIMD rasterizer (Google Highway with run-time dispatch, tiles, oneTBB).
# It links the scene model only: never reference/formulas or reference/render (the oracle must
# not share code with what it checks).
add_library(shadeproof_fast STATIC
  src/frame_setup.cpp
  src/normals.cpp
  src/triangle_setup.cpp
  src/binning.cpp
  src/render.cc
  src/test_hooks.cc
  src/fast_renderer.cpp)
add_library(shadeproof::fast ALIAS shadeproof_fast)
target_include_directories(shadeproof_fast PUBLIC include PRIVATE src)
target_link_libraries(shadeproof_fast
  PUBLIC shadeproof::model
  PRIVATE hwy::hwy hwy::hwy_contrib TBB::tbb shadeproof::warnings shadeproof::opt_fast)

# Fault injection (src/faults.hpp): a second copy of the library, the same sources with every
# fault point compiled in (SHADEPROOF_FAULT selects one at run time), for `shadeproof-faulty`
# and the test that the gate catches each fault. shadeproof_fast itself never contains fault
# code. OFF skips both (saves compiling the library twice).
option(SHADEPROOF_FAULT_INJECTION "Build shadeproof_fast_faulty and shadeproof-faulty" ON)
if(SHADEPROOF_FAULT_INJECTION)
  get_target_property(shadeproof_fast_sources shadeproof_fast SOURCES)
  add_library(shadeproof_fast_faulty STATIC ${shadeproof_fast_sources})
  target_include_directories(shadeproof_fast_faulty PUBLIC include PRIVATE src)
  target_link_libraries(shadeproof_fast_faulty
    PUBLIC shadeproof::model
    PRIVATE hwy::hwy hwy::hwy_contrib TBB::tbb shadeproof::warnings shadeproof::opt_fast)
  target_compile_definitions(shadeproof_fast_faulty PRIVATE SHADEPROOF_FAULT_INJECTION=1)
endif()

if(SHADEPROOF_BUILD_BENCHMARKS)
  # The benchmark scenes, also drawn by llvmpipe in comparisons/mesa/bench.
  add_library(shadeproof_bench_scenes STATIC bench/scenes.cpp)
  target_include_directories(shadeproof_bench_scenes PUBLIC bench)
  target_link_libraries(shadeproof_bench_scenes
    PUBLIC shadeproof::model PRIVATE shadeproof::warnings shadeproof::opt_fast)
  add_executable(fast_bench bench/fast_bench.cc)
  target_include_directories(fast_bench PRIVATE src)
  target_link_libraries(fast_bench PRIVATE shadeproof::fast shadeproof_bench_scenes hwy::hwy
    hwy::hwy_contrib TBB::tbb benchmark::benchmark shadeproof::warnings shadeproof::opt_fast)
  target_compile_definitions(fast_bench PRIVATE
    SHADEPROOF_SCENE_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")
endif()
