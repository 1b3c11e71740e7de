# comparisons/compare: image metrics, coverage differences, idiff-style thresholds and verdict,
# the JSON and text reports and the diff, heatmap and mask images of `shadeproof compare`.
file(GLOB shadeproof_compare_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(shadeproof_compare STATIC ${shadeproof_compare_sources})
add_library(shadeproof::compare ALIAS shadeproof_compare)
target_include_directories(shadeproof_compare PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadeproof_compare
  PUBLIC shadeproof::model nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:shadeproof::warnings> $<BUILD_INTERFACE:shadeproof::opt_reference>)
