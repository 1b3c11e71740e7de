# `cmake --install BUILD --prefix P`: the public headers, the libraries and a CMake package
# (lib/cmake/shadeproof: shadeproofConfig.cmake, shadeproofConfigVersion.cmake and the exported
# targets shadeproof::formulas, shadeproof::model, shadeproof::reference, shadeproof::compare,
# shadeproof::testing (shadeproof/testing.hpp, GoogleTest assertions against the truth),
# their Debian dependencies found again by find_dependency), and lib/pkgconfig/shadeproof.pc
# for builds without CMake. examples/consumer is a project that uses it (docs/library.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(shadeproof_installed_libraries
  shadeproof_formulas shadeproof_model shadeproof_reference shadeproof_compare)
set_target_properties(shadeproof_formulas PROPERTIES EXPORT_NAME formulas)
set_target_properties(shadeproof_model PROPERTIES EXPORT_NAME model)
set_target_properties(shadeproof_reference PROPERTIES EXPORT_NAME reference)
set_target_properties(shadeproof_compare PROPERTIES EXPORT_NAME compare)
if(TARGET shadeproof_testing)  # built where GoogleTest is found
  list(APPEND shadeproof_installed_libraries shadeproof_testing)
  set_target_properties(shadeproof_testing PROPERTIES EXPORT_NAME testing)
  install(FILES ${PROJECT_SOURCE_DIR}/comparisons/formulas/include/shadeproof/testing.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadeproof)
endif()

install(TARGETS ${shadeproof_installed_libraries}
  EXPORT shadeproofTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(headers reference/formulas reference/model reference/render comparisons/compare)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${headers}/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
endforeach()

# The C ABI of `shadeproof formulas --variant` (a user's variant library includes it).
install(FILES ${PROJECT_SOURCE_DIR}/comparisons/formulas/include/shadeproof/formulas_report/variant_abi.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadeproof/formulas_report)

set(shadeproof_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/shadeproof)
install(EXPORT shadeproofTargets NAMESPACE shadeproof:: DESTINATION ${shadeproof_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/shadeproofConfig.cmake.in
  ${PROJECT_BINARY_DIR}/shadeproofConfig.cmake INSTALL_DESTINATION ${shadeproof_cmake_dir})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shadeproofConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shadeproofConfig.cmake
              ${PROJECT_BINARY_DIR}/shadeproofConfigVersion.cmake
        DESTINATION ${shadeproof_cmake_dir})

configure_file(${PROJECT_SOURCE_DIR}/cmake/shadeproof.pc.in ${PROJECT_BINARY_DIR}/shadeproof.pc
  @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/shadeproof.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
