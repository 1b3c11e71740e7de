# comparisons/mesa: OpenGL through Mesa (OSMesa, the llvmpipe and softpipe Gallium drivers) as
# an external reference (docs/mesa.md). Built when OSMesa's development files are installed
# (Debian libosmesa6-dev); without them the backend is not in the build and reports itself
# unavailable.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(NOT OSMESA_FOUND)
  message(STATUS "shadeproof: OSMesa not found (libosmesa6-dev): the mesa backend is left out")
  return()
endif()

set(shadeproof_mesa_shaders
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/interface.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/lighting.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/pixel_lighting.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/pixel_lighting.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/vertex_lighting.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/vertex_lighting.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fixed_function.frag)
set(shadeproof_mesa_embedded ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp)
list(JOIN shadeproof_mesa_shaders "|" shadeproof_mesa_shader_arg)  # one argument, no ';' 
add_custom_command(
  OUTPUT ${shadeproof_mesa_embedded}
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${shadeproof_mesa_shader_arg}"
          -DOUTPUT=${shadeproof_mesa_embedded} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shadeproof_mesa_shaders} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding the Mesa backend's shaders"
  VERBATIM)

set(shadeproof_mesa_sources
  src/backend.cpp
  src/classify.cpp
  src/faults.cpp
  src/geometry.cpp
  src/gl_frame.cpp
  src/gl_uniforms.cpp
  src/program.cpp
  ${shadeproof_mesa_embedded})
# The clean library, and with SHADEPROOF_FAULT_INJECTION its fault-injection copy for
# `shadeproof-faulty` (src/faults.hpp: SHADEPROOF_MESA_FAULT selects a mutation of the shaders
# or of the set-up at run time).
set(shadeproof_mesa_libraries shadeproof_mesa)
if(SHADEPROOF_FAULT_INJECTION)
  list(APPEND shadeproof_mesa_libraries shadeproof_mesa_faulty)
endif()
foreach(lib IN LISTS shadeproof_mesa_libraries)
  add_library(${lib} STATIC ${shadeproof_mesa_sources})
  target_include_directories(${lib} PUBLIC include PRIVATE src)
  target_compile_definitions(${lib} PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(${lib}
    PUBLIC shadeproof::model
    PRIVATE PkgConfig::OSMESA shadeproof::warnings shadeproof::opt_reference)
endforeach()
add_library(shadeproof::mesa ALIAS shadeproof_mesa)
if(TARGET shadeproof_mesa_faulty)
  target_compile_definitions(shadeproof_mesa_faulty PRIVATE SHADEPROOF_FAULT_INJECTION=1)
endif()

# llvmpipe against the fast path on the fast path's benchmark scenes (bench/mesa_bench.cc).
if(SHADEPROOF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
