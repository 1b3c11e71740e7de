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
