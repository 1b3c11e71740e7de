# tests/fuzz: fuzz targets of every input format shadeproof reads (fuzz_targets.hpp) and, in
# every build, the replay of their corpora as a GoogleTest (fuzz_replay_tests) after
# fuzz_seeds has written the binary seeds (CTest fixture). In a fuzzing build
# (SHADEPROOF_FUZZING, cmake/ShadeproofSanitizers.cmake) also one libFuzzer executable per
# target; scripts/fuzz.sh builds and runs them.
add_library(shadeproof_fuzz_targets STATIC model_targets.cpp harness_targets.cpp)
target_include_directories(shadeproof_fuzz_targets
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
         ${PROJECT_SOURCE_DIR}/reference/model/src)  # obj_load.hpp: the OBJ reader
target_link_libraries(shadeproof_fuzz_targets
  PUBLIC shadeproof::model shadeproof::harness_inputs PRIVATE shadeproof::warnings)
target_compile_definitions(shadeproof_fuzz_targets PRIVATE
  SHADEPROOF_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/comparisons/scenes")

add_executable(fuzz_seeds seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE shadeproof::model shadeproof::harness_inputs
  OpenEXR::OpenEXR PNG::PNG shadeproof::warnings)
set(shadeproof_fuzz_seed_dir "${CMAKE_CURRENT_BINARY_DIR}/seeds")
add_test(NAME fuzz_seeds COMMAND fuzz_seeds "${shadeproof_fuzz_seed_dir}")
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)

add_executable(fuzz_replay_tests replay_test.cpp)
target_link_libraries(fuzz_replay_tests PRIVATE shadeproof_fuzz_targets GTest::gtest_main
  shadeproof::warnings)
target_compile_definitions(fuzz_replay_tests PRIVATE
  SHADEPROOF_FUZZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SHADEPROOF_FUZZ_PROJECT_DIR="${PROJECT_SOURCE_DIR}"
  SHADEPROOF_FUZZ_SEED_DIR="${shadeproof_fuzz_seed_dir}")
gtest_discover_tests(fuzz_replay_tests DISCOVERY_TIMEOUT 30
  PROPERTIES FIXTURES_REQUIRED fuzz_seeds)

if(NOT SHADEPROOF_FUZZING)
  return()
endif()
set(shadeproof_fuzz_executables fuzz_seeds fuzz_replay_tests)
foreach(target scene_json obj exr png gate summary)
  add_executable(fuzz_${target} fuzz_entry.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE SHADEPROOF_FUZZ_TARGET=${target})
  target_link_libraries(fuzz_${target} PRIVATE shadeproof_fuzz_targets)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND shadeproof_fuzz_executables fuzz_${target})
endforeach()
# `cmake --build DIR --target fuzzers`: everything scripts/fuzz.sh runs.
add_custom_target(fuzzers DEPENDS ${shadeproof_fuzz_executables})
