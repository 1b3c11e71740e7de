# reference/model: the scene model shared by every backend — data (scene.hpp, image.hpp),
# the scene.json loader with its OBJ reader and primitive generators, and image I/O.
file(GLOB shadeproof_model_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(shadeproof_model STATIC ${shadeproof_model_sources})
add_library(shadeproof::model ALIAS shadeproof_model)
target_include_directories(shadeproof_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shadeproof_model
  PUBLIC Eigen3::Eigen Boost::headers OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json
  # tinyobjloader's double build: OBJ coordinates are read as doubles, like the rest of the
  # scene, and rounded to float only where a float32 backend asks (rounded_to_float32).
  PRIVATE tinyobjloader::tinyobjloader_double
          $<BUILD_INTERFACE:shadeproof::warnings> $<BUILD_INTERFACE:shadeproof::opt_reference>)
