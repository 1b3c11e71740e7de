# fast_tests: the SIMD rasterizer on every compiled Highway target plus the scalar fallback.
add_executable(fast_tests
  raster_test.cpp
  shading_test.cpp
  targets_test.cpp)
target_include_directories(fast_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fast_tests PRIVATE shadeproof::fast shadeproof::model GTest::gtest_main
  shadeproof::warnings)
gtest_discover_tests(fast_tests DISCOVERY_TIMEOUT 60)
