# mesa_tests: the Mesa backend's internals (comparisons/mesa/src), when the backend is built.
if(NOT TARGET shadeproof_mesa)
  return()
endif()
file(GLOB mesa_test_sources CONFIGURE_DEPENDS *_test.cpp)
add_executable(mesa_tests ${mesa_test_sources})
target_include_directories(mesa_tests PRIVATE ${PROJECT_SOURCE_DIR}/comparisons/mesa/src)
target_link_libraries(mesa_tests PRIVATE shadeproof_mesa shadeproof::model GTest::gtest_main
  shadeproof::warnings)
target_compile_definitions(mesa_tests PRIVATE
  SHADEPROOF_SCENES_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")
gtest_discover_tests(mesa_tests DISCOVERY_TIMEOUT 60)
