# comparisons/povray: POV-Ray 3.7 as an external reference (docs/povray.md) — the SDL
# exporter, the term classification and the headless runner.
add_library(shadeproof_povray STATIC
  src/backend.cpp
  src/export_sdl.cpp
  src/map_lights.cpp
  src/map_materials.cpp
  src/map_objects.cpp
  src/mapping.cpp)
add_library(shadeproof::povray ALIAS shadeproof_povray)
target_include_directories(shadeproof_povray PUBLIC include PRIVATE src)
target_link_libraries(shadeproof_povray
  PUBLIC shadeproof::model
  PRIVATE shadeproof::warnings shadeproof::opt_reference)
