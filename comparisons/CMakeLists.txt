# comparisons/: the harness libraries and the `shadeproof` command line.
# Each harness part is a folder with its own CMakeLists.txt defining shadeproof::<part>.
# The external backends come before the harness, which links those that were built.
foreach(part compare povray mesa harness formulas)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()

# The executable: main.cpp plus one cmd_<name>.cpp per subcommand (they self-register).
file(GLOB shadeproof_cli_commands CONFIGURE_DEPENDS cli/cmd_*.cpp)
add_executable(shadeproof cli/main.cpp cli/command.cpp ${shadeproof_cli_commands})
target_include_directories(shadeproof PRIVATE cli ${PROJECT_SOURCE_DIR}/reference/model/include)
target_link_libraries(shadeproof PRIVATE CLI11::CLI11 shadeproof::warnings shadeproof::opt_reference)
foreach(lib model reference fast compare harness povray mesa formulas_report)
  if(TARGET shadeproof::${lib})
    target_link_libraries(shadeproof PRIVATE shadeproof::${lib})
    string(TOUPPER ${lib} LIB)
    target_compile_definitions(shadeproof PRIVATE SHADEPROOF_HAVE_${LIB}=1)
  endif()
endforeach()
set_target_properties(shadeproof PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# shadeproof-faulty: the same command line linked to the fast path's fault-injection copy.
include(${CMAKE_CURRENT_LIST_DIR}/cli/CMakeLists.txt)
