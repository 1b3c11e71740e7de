# povray_tests: exporter golden text, classification table, runner failure paths, and the
# POV-Ray facts verified by test renders against closed-form values (skipped, reported as
# unavailable, when povray is not installed).
file(GLOB povray_test_sources CONFIGURE_DEPENDS *_test.cpp)
add_executable(povray_tests ${povray_test_sources})
target_include_directories(povray_tests PRIVATE ${PROJECT_SOURCE_DIR}/comparisons/povray/src)
target_link_libraries(povray_tests PRIVATE shadeproof::povray shadeproof::model GTest::gtest_main
  shadeproof::warnings)
if(TARGET shadeproof::reference)
  target_link_libraries(povray_tests PRIVATE shadeproof::reference)
  target_compile_definitions(povray_tests PRIVATE SHADEPROOF_HAVE_REFERENCE=1)
endif()
gtest_discover_tests(povray_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(povray_tests PRIVATE
  SHADEPROOF_SCENES_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")
