# comparisons/harness: the suite runner behind `shadeproof run` and `shadeproof report`:
# gate files, suite discovery and sharding, the backends, the reports and their merge.
file(GLOB shadeproof_harness_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(shadeproof_harness STATIC ${shadeproof_harness_sources})
add_library(shadeproof::harness ALIAS shadeproof_harness)
target_include_directories(shadeproof_harness PUBLIC include)
target_link_libraries(shadeproof_harness
  PUBLIC shadeproof::model
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG shadeproof::warnings shadeproof::opt_reference)
# The plot step runs Debian's python3 on the scripts in reports/tools/ (found beside the
# sources; SHADEPROOF_TOOLS_DIR and SHADEPROOF_PYTHON override both at run time).
target_compile_definitions(shadeproof_harness PRIVATE
  SHADEPROOF_PYTHON3="${Python3_EXECUTABLE}"
  SHADEPROOF_TOOLS_DIR="${PROJECT_SOURCE_DIR}/reports/tools")
# The backends and the comparison library, each only when its target exists, so the build
# never breaks while one of them is not there yet.
foreach(lib reference fast compare)
  if(TARGET shadeproof::${lib})
    target_link_libraries(shadeproof_harness PRIVATE shadeproof::${lib})
    string(TOUPPER ${lib} LIB)
    target_compile_definitions(shadeproof_harness PRIVATE SHADEPROOF_HARNESS_HAVE_${LIB}=1)
  endif()
endforeach()
# The povray library is added after this folder (comparisons/CMakeLists.txt), so its target
# does not exist yet: linked by name, resolved when the build is generated.
if(EXISTS "${PROJECT_SOURCE_DIR}/comparisons/povray/CMakeLists.txt")
  target_link_libraries(shadeproof_harness PRIVATE shadeproof::povray)
  target_compile_definitions(shadeproof_harness PRIVATE SHADEPROOF_HARNESS_HAVE_POVRAY=1)
endif()
