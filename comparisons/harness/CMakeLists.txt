# comparisons/harness: the suite runner behind `shadeproof run` and `shadeproof report`:
# gate files, suite discovery and sharding, the backends, the reports and their merge.
# The sources are compiled once (an object library) and archived twice when fault injection
# is on: shadeproof_harness with the fast path, shadeproof_harness_faulty with its faulty copy
# (fast/CMakeLists.txt), for `shadeproof-faulty`.
#
# The input files it reads (gate.json, a shard's summary.json) are parsed by a library of their
# own that needs only the model: the fuzz targets (tests/fuzz) link it without the backends.
set(shadeproof_harness_input_sources
  src/configuration.cpp src/gate.cpp src/io_util.cpp src/results.cpp src/summary_json.cpp)
list(TRANSFORM shadeproof_harness_input_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
add_library(shadeproof_harness_inputs STATIC ${shadeproof_harness_input_sources})
add_library(shadeproof::harness_inputs ALIAS shadeproof_harness_inputs)
target_include_directories(shadeproof_harness_inputs PUBLIC include)
target_link_libraries(shadeproof_harness_inputs
  PUBLIC shadeproof::model
  PRIVATE nlohmann_json::nlohmann_json shadeproof::warnings shadeproof::opt_reference)

file(GLOB shadeproof_harness_sources CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM shadeproof_harness_sources ${shadeproof_harness_input_sources})
add_library(shadeproof_harness_objects OBJECT ${shadeproof_harness_sources})
target_include_directories(shadeproof_harness_objects PUBLIC include)
target_link_libraries(shadeproof_harness_objects
  PUBLIC shadeproof::model shadeproof::harness_inputs
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG shadeproof::warnings shadeproof::opt_reference)
# The plot step runs Debian's python3 on the scripts in reports/tools/ (found beside the
# sources; SHADEPROOF_TOOLS_DIR and SHADEPROOF_PYTHON override both at run time).
target_compile_definitions(shadeproof_harness_objects PRIVATE
  SHADEPROOF_PYTHON3="${Python3_EXECUTABLE}"
  SHADEPROOF_TOOLS_DIR="${PROJECT_SOURCE_DIR}/reports/tools")
# The backends and the comparison library, each only when its target exists, so the build
# never breaks while one of them is not there yet. The fast path is compiled against its
# header only; which copy is linked is the archive's choice below.
foreach(lib reference fast compare mesa)
  if(TARGET shadeproof::${lib})
    if(lib STREQUAL "fast" OR lib STREQUAL "mesa")
      target_include_directories(shadeproof_harness_objects PRIVATE
        $<TARGET_PROPERTY:shadeproof_${lib},INTERFACE_INCLUDE_DIRECTORIES>)
    else()
      target_link_libraries(shadeproof_harness_objects PUBLIC shadeproof::${lib})
    endif()
    string(TOUPPER ${lib} LIB)
    target_compile_definitions(shadeproof_harness_objects PRIVATE SHADEPROOF_HARNESS_HAVE_${LIB}=1)
  endif()
endforeach()
# The povray library (always built: it needs nothing at build time).
if(EXISTS "${PROJECT_SOURCE_DIR}/comparisons/povray/CMakeLists.txt")
  target_link_libraries(shadeproof_harness_objects PUBLIC shadeproof::povray)
  target_compile_definitions(shadeproof_harness_objects PRIVATE SHADEPROOF_HARNESS_HAVE_POVRAY=1)
endif()

add_library(shadeproof_harness STATIC)  # its objects: linking the object library adds them
add_library(shadeproof::harness ALIAS shadeproof_harness)
target_link_libraries(shadeproof_harness PUBLIC shadeproof_harness_objects)
# The fast path and Mesa each have a fault-injection copy: the clean ones here, the faulty ones
# in shadeproof_harness_faulty.
foreach(lib fast mesa)
  if(TARGET shadeproof::${lib})
    target_link_libraries(shadeproof_harness PRIVATE shadeproof::${lib})
  endif()
endforeach()
if(TARGET shadeproof_fast_faulty)
  add_library(shadeproof_harness_faulty STATIC)
  target_link_libraries(shadeproof_harness_faulty
    PUBLIC shadeproof_harness_objects PRIVATE shadeproof_fast_faulty)
  if(TARGET shadeproof_mesa_faulty)
    target_link_libraries(shadeproof_harness_faulty PRIVATE shadeproof_mesa_faulty)
  endif()
endif()
