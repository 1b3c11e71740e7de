# cmake -D BUILD_DIR=… -D SOURCE_DIR=… -D WORK_DIR=… -D GENERATOR=… -P consumer_test.cmake
# Installs BUILD_DIR into WORK_DIR/prefix, builds SOURCE_DIR/examples/consumer against it with
# find_package alone (no path into the source or build tree), runs it, and checks the
# pkg-config file. Any step failing fails the test with its output.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(file lib/cmake/shadeproof/shadeproofConfig.cmake
             lib/cmake/shadeproof/shadeproofConfigVersion.cmake
             lib/cmake/shadeproof/shadeproofTargets.cmake lib/pkgconfig/shadeproof.pc
             include/shadeproof/formulas/formulas.hpp include/shadeproof/model/scene.hpp
             include/shadeproof/render/reference_renderer.hpp
             include/shadeproof/compare/comparison.hpp lib/libshadeproof_model.a
             lib/libshadeproof_reference.a lib/libshadeproof_compare.a
             lib/libshadeproof_testing.a include/shadeproof/testing.hpp)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()
# Nothing of the source or build tree may leak into the exported targets.
file(READ "${prefix}/lib/cmake/shadeproof/shadeproofTargets.cmake" targets)
foreach(tree "${SOURCE_DIR}" "${BUILD_DIR}")
  string(FIND "${targets}" "${tree}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "shadeproofTargets.cmake names ${tree}")
  endif()
endforeach()

step("configuring examples/consumer" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer"
     -B "${WORK_DIR}/build" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release
     "-DCMAKE_PREFIX_PATH=${prefix}")
step("building examples/consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
step("running the consumer" "${WORK_DIR}/build/consumer")
message(STATUS "${step_output}")
foreach(expected "blinn_specular: naive float" "ulp apart"
                 "reference at 53 bits against 113: ")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer's output lacks '${expected}':\n${step_output}")
  endif()
endforeach()

# The consumer's GoogleTest on shadeproof::testing: it passes, and prints what the naive
# implementations get.
step("running the consumer's tests" "${WORK_DIR}/build/consumer_tests")
foreach(expected "[  PASSED  ] 2 tests" "blinn_specular: naive_blinn is"
                 "ulp from the truth" "bits of error"
                 "attenuation_polynomial: naive_attenuation over the stiff cases")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer's tests' output lacks '${expected}':\n${step_output}")
  endif()
endforeach()
message(STATUS "${step_output}")

# pkg-config: the file is found under the prefix and names our libraries and headers.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
step("pkg-config --cflags --libs shadeproof" ${PKG_CONFIG} --cflags --libs shadeproof)
foreach(expected "-lshadeproof_reference" "-lshadeproof_model" "/include")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "pkg-config's flags lack '${expected}': ${step_output}")
  endif()
endforeach()
message(STATUS "pkg-config: ${step_output}")
