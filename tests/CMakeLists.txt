# One GoogleTest binary per part of the pipeline, discovered by CTest.
foreach(part model formulas render fast comparisons povray mesa faults fuzz testing install)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
