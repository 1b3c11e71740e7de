# comparisons/compare: image metrics, coverage differences, idiff-style thresholds and verdict,
# the JSON and text reports and the diff, heatmap and mask images of `shadeproof compare`.
file(GLOB shadeproof_compare_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(shadeproof_compare STATIC ${shadeproof_compare_sources})
add_library(shadeproof::compare ALIAS shadeproof_compare)
target_include_directories(shadeproof_compare PUBLIC include)
target_link_libraries(shadeproof_compare
  PUBLIC shadeproof::model nlohmann_json::nlohmann_json
  PRIVATE shadeproof::warnings shadeproof::opt_reference)
