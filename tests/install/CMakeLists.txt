# The installed package from outside: `cmake --install` into a fresh prefix, then
# examples/consumer configured with find_package(shadeproof CONFIG REQUIRED), built and run,
# its variant library measured by `shadeproof formulas --variant`, and the pkg-config file
# asked for its flags (consumer_test.cmake).
add_test(NAME Install.ConsumerFindsBuildsAndRunsAgainstAFreshInstall
  COMMAND ${CMAKE_COMMAND}
          -D BUILD_DIR=${PROJECT_BINARY_DIR}
          -D SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -D GENERATOR=${CMAKE_GENERATOR}
          -D CLI=$<TARGET_FILE:shadeproof>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(Install.ConsumerFindsBuildsAndRunsAgainstAFreshInstall PROPERTIES
  TIMEOUT 600 RUN_SERIAL FALSE)
