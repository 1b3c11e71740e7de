# tests/testing: shadeproof/testing.hpp (shadeproof::testing), in a binary of its own: it holds
# a copy of the formulas report's catalogue compiled without the fast path, which must never be
# linked beside shadeproof::formulas_report's (the same symbols, two definitions).
if(TARGET shadeproof::testing)
  add_executable(testing_helper_tests helper_test.cpp)
  target_link_libraries(testing_helper_tests PRIVATE shadeproof::testing GTest::gtest_main
                                                     shadeproof::warnings)
  target_compile_definitions(testing_helper_tests PRIVATE SHADEPROOF_HAVE_TESTING_HELPER=1)
  gtest_discover_tests(testing_helper_tests DISCOVERY_TIMEOUT 30)
endif()
