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
             lib/libshadeproof_testing.a include/shadeproof/testing.hpp
             include/shadeproof/formulas_report/variant_abi.h)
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

# The consumer's variant library in the accuracy report: its column, its figures.
set(report "${WORK_DIR}/formulas.json")
step("shadeproof formulas --variant" "${CLI}" formulas --only blinn_specular --samples 50
     --no-timing --variant "consumer=${WORK_DIR}/build/libconsumer_variant.so" --json "${report}")
file(READ "${report}" json)
string(JSON user_name GET "${json}" user_variants 0 name)
string(JSON implemented GET "${json}" user_variants 0 implemented 0)
if(NOT user_name STREQUAL "consumer" OR NOT implemented STREQUAL "blinn_specular")
  message(FATAL_ERROR "the report does not name the consumer's variant: ${user_name} ${implemented}")
endif()
string(JSON rows LENGTH "${json}" measurements)
set(consumer_rows 0)
math(EXPR last "${rows} - 1")
foreach(i RANGE ${last})
  string(JSON variant GET "${json}" measurements ${i} variant)
  if(variant STREQUAL "consumer")
    math(EXPR consumer_rows "${consumer_rows} + 1")
    string(JSON compared GET "${json}" measurements ${i} compared)
    if(compared EQUAL 0)
      string(JSON set GET "${json}" measurements ${i} input_set)
      string(FIND "${set}" "nan_inf" nan_set)
      if(nan_set EQUAL -1)
        message(FATAL_ERROR "the consumer's variant compared no point on ${set}")
      endif()
    endif()
  endif()
endforeach()
if(consumer_rows EQUAL 0)
  message(FATAL_ERROR "the report has no row of the consumer's variant")
endif()
message(STATUS "formulas --variant: ${consumer_rows} rows of the consumer's variant")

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
