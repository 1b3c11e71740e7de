# tests/comparisons: image I/O (EXR, PNG), the comparison metrics, thresholds and verdicts.
file(GLOB comparisons_test_sources CONFIGURE_DEPENDS *_test.cpp)
add_executable(comparisons_tests ${comparisons_test_sources})
target_link_libraries(comparisons_tests PRIVATE ZLIB::ZLIB
  shadeproof::model OpenEXR::OpenEXR PNG::PNG GTest::gtest_main shadeproof::warnings)
foreach(lib compare harness formulas_report)
  if(TARGET shadeproof::${lib})
    target_link_libraries(comparisons_tests PRIVATE shadeproof::${lib})
  endif()
endforeach()
gtest_discover_tests(comparisons_tests DISCOVERY_TIMEOUT 30)
# The command-line test runs the `shadeproof` executable.
target_link_libraries(comparisons_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(comparisons_tests PRIVATE SHADEPROOF_CLI="$<TARGET_FILE:shadeproof>")
add_dependencies(comparisons_tests shadeproof)
