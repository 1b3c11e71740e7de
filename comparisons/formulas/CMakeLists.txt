# comparisons/formulas: `shadeproof formulas`, the accuracy of every lecture formula, variant by
# variant (naive float32, double, the fast path's float32 kernels), against MPFR at 256 bits
# (itself checked against 512 bits), on seeded random and named stiff input sets.
file(GLOB shadeproof_formulas_report_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(shadeproof_formulas_report STATIC ${shadeproof_formulas_report_sources})
add_library(shadeproof::formulas_report ALIAS shadeproof_formulas_report)
target_include_directories(shadeproof_formulas_report PUBLIC include
  # The reference's vertex normals (world.hpp, header-only templates): the oracle's own code.
  PRIVATE ${PROJECT_SOURCE_DIR}/reference/render/src)
target_link_libraries(shadeproof_formulas_report
  PUBLIC shadeproof::model nlohmann_json::nlohmann_json
  PRIVATE shadeproof::formulas shadeproof::warnings shadeproof::opt_reference)
# The fast path's kernels are reached through its own test hook (never a copy of them).
if(TARGET shadeproof::fast)
  target_link_libraries(shadeproof_formulas_report PRIVATE shadeproof::fast)
  target_compile_definitions(shadeproof_formulas_report PRIVATE SHADEPROOF_HAVE_FAST=1)
endif()
# The plot step runs Debian's python3 on reports/tools/plot_formulas.py (found beside the
# sources; SHADEPROOF_TOOLS_DIR and SHADEPROOF_PYTHON override both at run time).
target_compile_definitions(shadeproof_formulas_report PRIVATE
  SHADEPROOF_PYTHON3="${Python3_EXECUTABLE}"
  SHADEPROOF_TOOLS_DIR="${PROJECT_SOURCE_DIR}/reports/tools")

# shadeproof::testing (installed; docs/library.md): shadeproof/testing.hpp, GoogleTest
# assertions of a user's float formula against the truth, on this catalogue compiled without
# the fast path (its formulas, input sets and 256-bit reference). Its catalogue has the same
# symbols as shadeproof::formulas_report's: no binary may link both (tests/testing is a binary
# of its own).
if(TARGET GTest::gtest)
  file(GLOB shadeproof_testing_catalogue CONFIGURE_DEPENDS src/catalogue*.cpp)
  add_library(shadeproof_testing STATIC src/testing.cpp src/measure.cpp src/contracts.cpp
                                        ${shadeproof_testing_catalogue})
  add_library(shadeproof::testing ALIAS shadeproof_testing)
  # The fast path's hook names (an enum) label the catalogue's fast forms; nothing of the fast
  # path is called or linked. The helpers only those forms use are then unused.
  target_include_directories(shadeproof_testing
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/reference/render/src ${PROJECT_SOURCE_DIR}/fast/include)
  target_compile_definitions(shadeproof_testing PRIVATE SHADEPROOF_CATALOGUE_HOOK_NAMES=1)
  target_compile_options(shadeproof_testing PRIVATE -Wno-unused-function)
  target_link_libraries(shadeproof_testing
    PUBLIC GTest::gtest
    PRIVATE shadeproof::formulas shadeproof::model nlohmann_json::nlohmann_json
            $<BUILD_INTERFACE:shadeproof::warnings> $<BUILD_INTERFACE:shadeproof::opt_reference>)
endif()
