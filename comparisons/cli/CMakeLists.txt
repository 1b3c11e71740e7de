# shadeproof-faulty: the same command line as `shadeproof` (the same sources), linked to the
# fast path's fault-injection copy (fast/CMakeLists.txt, SHADEPROOF_FAULT_INJECTION) through
# the harness archive that carries it. SHADEPROOF_FAULT=<name> in its environment selects the
# fault (fast/src/faults.hpp); without it, it renders as `shadeproof` does.
# Included at the end of comparisons/CMakeLists.txt, when every library exists; a second
# inclusion does nothing.
if(TARGET shadeproof_fast_faulty AND TARGET shadeproof_harness_faulty AND
   NOT TARGET shadeproof-faulty)
  set(cli "${PROJECT_SOURCE_DIR}/comparisons/cli")
  file(GLOB shadeproof_faulty_commands CONFIGURE_DEPENDS ${cli}/cmd_*.cpp)
  add_executable(shadeproof-faulty ${cli}/main.cpp ${cli}/command.cpp ${shadeproof_faulty_commands})
  target_include_directories(shadeproof-faulty PRIVATE ${cli} ${PROJECT_SOURCE_DIR}/reference/model/include)
  target_link_libraries(shadeproof-faulty PRIVATE CLI11::CLI11 shadeproof::warnings shadeproof::opt_reference)
  # Not formulas_report: it links the clean fast path (its kernels), and a program must hold
  # one copy of the fast path only. `shadeproof-faulty formulas` is therefore not available.
  foreach(lib model reference fast compare harness povray mesa)
    string(TOUPPER ${lib} LIB)
    if(lib STREQUAL "fast")
      target_link_libraries(shadeproof-faulty PRIVATE shadeproof_fast_faulty)
    elseif(lib STREQUAL "mesa" AND TARGET shadeproof_mesa_faulty)
      target_link_libraries(shadeproof-faulty PRIVATE shadeproof_mesa_faulty)
    elseif(lib STREQUAL "harness")
      target_link_libraries(shadeproof-faulty PRIVATE shadeproof_harness_faulty)
    elseif(TARGET shadeproof::${lib})
      target_link_libraries(shadeproof-faulty PRIVATE shadeproof::${lib})
    else()
      continue()
    endif()
    target_compile_definitions(shadeproof-faulty PRIVATE SHADEPROOF_HAVE_${LIB}=1)
  endforeach()
  set_target_properties(shadeproof-faulty PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
endif()
