# reference/formulas: every formula of the lecture as a small function template on the scalar
# type (float, double, long double, float128, cpp_bin_float_50, MPFR at any precision).
# Header-only. Consumers compile it with shadeproof::opt_reference (strict IEEE, no
# contraction): the formulas are transcribed as written, and their accuracy comes from the
# precision they are instantiated at, never from compiler rewriting.
add_library(shadeproof_formulas INTERFACE)
add_library(shadeproof::formulas ALIAS shadeproof_formulas)
target_include_directories(shadeproof_formulas INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The enums of the scene model (Attenuation, SpecularModel, Environment, ...) come from
# shadeproof::model.
if(TARGET shadeproof::model)
  set(shadeproof_formulas_model shadeproof::model)
else()
  set(shadeproof_formulas_model)
  target_include_directories(shadeproof_formulas INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/reference/model/include>)
endif()
target_link_libraries(shadeproof_formulas INTERFACE
  Eigen3::Eigen Boost::headers PkgConfig::MPFR PkgConfig::GMP ${QUADMATH_LIBRARY}
  ${shadeproof_formulas_model})
