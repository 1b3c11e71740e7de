# tests/faults: the standard suite's gate catches every fault injected into the fast path
# (fast/src/faults.hpp) and passes the clean build. Added by tests/CMakeLists.txt; a second
# inclusion does nothing. Paths are relative to this file, not to the including directory.
if(TARGET faults_tests OR NOT TARGET shadeproof_harness_faulty)
  return()
endif()
add_executable(faults_tests "${CMAKE_CURRENT_LIST_DIR}/gate_catches_faults_test.cpp")
target_include_directories(faults_tests PRIVATE "${PROJECT_SOURCE_DIR}/fast/src")
target_link_libraries(faults_tests PRIVATE shadeproof_harness_faulty shadeproof_fast_faulty
  GTest::gtest_main shadeproof::warnings)
target_compile_definitions(faults_tests PRIVATE
  SHADEPROOF_CLI="$<TARGET_FILE:shadeproof>"
  SHADEPROOF_FAULTY_CLI="$<TARGET_FILE:shadeproof-faulty>"
  SHADEPROOF_SCENE_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")
add_dependencies(faults_tests shadeproof shadeproof-faulty)
# One test of ~2 minutes on 2 cores (the reference renders once, then 13 fast-path runs).
gtest_discover_tests(faults_tests DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS faults TIMEOUT 1200)
