# reference/render: the reference renderer (the oracle). Raster and raycast visibility at any
# precision, shading through shadeproof::formulas only. The per-scalar instantiations live in
# their own translation units (render_at_*.cpp) so they compile in parallel.
add_library(shadeproof_reference STATIC
  src/render.cpp
  src/certify.cpp
  src/edges.cpp
  src/bvh.cpp
  src/parallel.cpp
  src/render_at_float.cpp
  src/render_at_double.cpp
  src/render_at_long_double.cpp
  src/render_at_float128.cpp
  src/render_at_mpfr.cpp)
add_library(shadeproof::reference ALIAS shadeproof_reference)
target_include_directories(shadeproof_reference
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_link_libraries(shadeproof_reference
  PUBLIC shadeproof::model
  PRIVATE shadeproof::formulas TBB::tbb $<BUILD_INTERFACE:shadeproof::warnings>
          $<BUILD_INTERFACE:shadeproof::opt_reference>)

if(SHADEPROOF_BUILD_BENCHMARKS)
  add_subdirectory(../bench ${CMAKE_CURRENT_BINARY_DIR}/bench)
endif()
