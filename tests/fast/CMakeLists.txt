# fast_tests: the SIMD rasterizer on every compiled Highway target plus the scalar fallback,
# and (when the reference renderer is built) its agreement with the reference.
add_executable(fast_tests
  raster_test.cpp
  shading_test.cpp
  targets_test.cpp
  hooks_test.cpp
  clip_test.cpp
  span_test.cpp
  setup_test.cpp
  vertices_test.cpp
  binning_test.cpp
  kernel_test.cpp
  determinism_test.cpp
  range_edges_test.cpp)
# clip_test.cpp, span_test.cpp, setup_test.cpp, vertices_test.cpp and binning_test.cpp
# check internal functions of the set-up and the rasterizer directly (fast/src/clip.hpp,
# span.hpp, vertex_math.hpp, binning.cpp).
target_include_directories(fast_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/fast/src)
target_link_libraries(fast_tests PRIVATE shadeproof::fast shadeproof::model GTest::gtest_main
  shadeproof::warnings)
target_compile_definitions(fast_tests PRIVATE
  SHADEPROOF_SCENE_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")
if(TARGET shadeproof::reference)
  target_sources(fast_tests PRIVATE agreement_test.cpp)
  target_link_libraries(fast_tests PRIVATE shadeproof::reference)
  target_compile_definitions(fast_tests PRIVATE
    SHADEPROOF_BOUNDS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/agreement_bounds.txt")
endif()
gtest_discover_tests(fast_tests DISCOVERY_TIMEOUT 60)
