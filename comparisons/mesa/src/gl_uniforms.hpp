// The scene's values as OpenGL state, for the fixed-function path and for the GLSL programs.
#pragma once

#include "geometry.hpp"
#include "program.hpp"

namespace shadeproof::mesa::detail {

// The lights of fixed-function lighting, given in eye space under an identity modelview.
void set_fixed_function_lights(const model::Scene& scene, const Geometry& g);
void set_fixed_function_material(const model::Material& m);

// Scene-wide uniforms (lights, viewer, environment, the eye's frame), once per program:
// sets p.lights_set.
void set_scene_uniforms(GlProgram& p, const model::Scene& scene, const Geometry& g);
// The object's material and shading, before each of its draws.
void set_material_uniforms(GlProgram& p, const model::Object& object, const model::Material& m);

}  // namespace shadeproof::mesa::detail
