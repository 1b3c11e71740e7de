# mesa_bench: the fast path's 1920×1080 benchmark scenes drawn by llvmpipe (in-process, through
# the backend's FrameSession) and by the fast path, alternating (fast/README.md, "Against
# llvmpipe"). Links the clean libraries only, never their fault-injection copies. Built with
# everything; not a test.
add_executable(mesa_bench mesa_bench.cc)
target_include_directories(mesa_bench PRIVATE ../src)
target_link_libraries(mesa_bench PRIVATE shadeproof_mesa shadeproof::fast shadeproof_bench_scenes
  benchmark::benchmark shadeproof::warnings shadeproof::opt_fast)
