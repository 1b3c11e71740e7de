# formulas_tests: the lecture's formulas at every precision (identities and closed forms per
# scalar type, convergence between p and 2p bits, correctly rounded output, precision
# dispatch). Split into several files: Boost.Multiprecision with Eigen is heavy to compile.
file(GLOB formulas_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(formulas_tests ${formulas_test_sources})
target_link_libraries(formulas_tests PRIVATE
  shadeproof::formulas shadeproof::warnings shadeproof::opt_reference GTest::gtest_main)
gtest_discover_tests(formulas_tests DISCOVERY_TIMEOUT 60)
