// The parts of map_scene (mapping.cpp), one file each.
#pragma once

#include "mapping.hpp"

namespace shadeproof::povray::detail {

void map_lights(const model::Scene& scene, Mapping& mapping);
void map_materials(const model::Scene& scene, Mapping& mapping);  // after map_lights
void map_objects(const model::Scene& scene, Mapping& mapping);    // after map_materials
void map_environment(const model::Scene& scene, Mapping& mapping);

// Whether material m is used by any object.
bool material_used(const model::Scene& scene, std::size_t m);
// Whether material m has a term that depends on the lights (diffuse or specular).
bool material_lit(const model::Scene& scene, std::size_t m);
// Whether material m has a specular term.
bool material_specular(const model::Material& material);

}  // namespace shadeproof::povray::detail
