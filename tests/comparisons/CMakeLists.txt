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

# User variants of `shadeproof formulas --variant` (formulas_variant_test.cpp): one library as
# it should be, one of another ABI version, one without the ABI function.
if(TARGET shadeproof::formulas_report)
  foreach(kind good abi2 no_abi)
    add_library(shadeproof_test_variant_${kind} MODULE variants/variant_library.cpp)
    target_include_directories(shadeproof_test_variant_${kind} PRIVATE
      ${PROJECT_SOURCE_DIR}/comparisons/formulas/include)
    # As the report's own variants are compiled: no contraction into FMA.
    target_compile_options(shadeproof_test_variant_${kind} PRIVATE -ffp-contract=off)
    add_dependencies(comparisons_tests shadeproof_test_variant_${kind})
    target_compile_definitions(comparisons_tests PRIVATE
      SHADEPROOF_TEST_VARIANT_${kind}="$<TARGET_FILE:shadeproof_test_variant_${kind}>")
  endforeach()
  target_compile_definitions(shadeproof_test_variant_abi2 PRIVATE SHADEPROOF_TEST_ABI=2)
  target_compile_definitions(shadeproof_test_variant_no_abi PRIVATE SHADEPROOF_TEST_NO_ABI=1)
endif()
