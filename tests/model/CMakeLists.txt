# tests/model: the scene loader, OBJ reader, primitives and scene functions (model_tests),
# and the JSON Schema check of every scene (model_schema).
file(GLOB model_test_sources CONFIGURE_DEPENDS *_test.cpp)
add_executable(model_tests ${model_test_sources})
target_link_libraries(model_tests PRIVATE shadeproof::model nlohmann_json::nlohmann_json
                      GTest::gtest_main shadeproof::warnings)
target_compile_definitions(model_tests PRIVATE
  SHADEPROOF_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHADEPROOF_SUITE_SCENES="${PROJECT_SOURCE_DIR}/comparisons/scenes")
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 30)

add_test(NAME model_schema
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
          --schema ${PROJECT_SOURCE_DIR}/schema/scene.schema.json
          --scenes ${PROJECT_SOURCE_DIR}/comparisons/scenes
          --data ${CMAKE_CURRENT_SOURCE_DIR}/data)
