# tests/render: the reference renderer (raster and raycast visibility, shading, certify).
add_executable(render_tests
  edges_test.cpp
  shading_test.cpp
  coverage_test.cpp
  raycast_test.cpp
  determinism_test.cpp
  interpolation_test.cpp
  bvh_test.cpp
  texture_test.cpp)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/reference/render/src)
target_link_libraries(render_tests PRIVATE
  shadeproof::reference shadeproof::formulas shadeproof::warnings shadeproof::opt_reference
  GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  SHADEPROOF_SCENE_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")
gtest_discover_tests(render_tests)
