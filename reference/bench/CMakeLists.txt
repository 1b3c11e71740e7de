# reference/bench: Google Benchmark programs for the reference renderer (added from
# reference/render/CMakeLists.txt when SHADEPROOF_BUILD_BENCHMARKS is on).
add_executable(reference_bench reference_bench.cpp)
target_link_libraries(reference_bench PRIVATE
  shadeproof::reference shadeproof::model shadeproof::warnings benchmark::benchmark)
