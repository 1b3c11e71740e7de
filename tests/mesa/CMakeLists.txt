# mesa_tests: the Mesa backend's classification, its renders against the reference (coverage,
# ids, colour), users' shaders (compile errors, hangs, the two examples through the gate), and
# its internals (comparisons/mesa/src: the frame session). Mesa is started for real; the
# binary is built only when the backend is.
if(NOT TARGET shadeproof::mesa)
  return()
endif()
file(GLOB mesa_test_sources CONFIGURE_DEPENDS *_test.cpp)
add_executable(mesa_tests ${mesa_test_sources})
target_link_libraries(mesa_tests PRIVATE shadeproof::mesa shadeproof::model GTest::gtest_main
  shadeproof::warnings)
if(TARGET shadeproof::reference)
  target_link_libraries(mesa_tests PRIVATE shadeproof::reference)
  target_compile_definitions(mesa_tests PRIVATE SHADEPROOF_HAVE_REFERENCE=1)
endif()
target_compile_definitions(mesa_tests PRIVATE
  SHADEPROOF_SCENES_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes"
  SHADEPROOF_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/comparisons/examples"
  SHADEPROOF_MESA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHADEPROOF_CLI="$<TARGET_FILE:shadeproof>")
target_include_directories(mesa_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/comparisons
  ${PROJECT_SOURCE_DIR}/comparisons/mesa/src)
add_dependencies(mesa_tests shadeproof)
gtest_discover_tests(mesa_tests DISCOVERY_TIMEOUT 60)
