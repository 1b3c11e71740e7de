// Scenes for the fast path's benchmarks, built in C++.
#pragma once

#include "shadeproof/model/scene.hpp"

namespace shadeproof::fast::bench {

// (a) A UV sphere of ~8k triangles filling ~90% of a 1920×1080 frame, Phong-shaded Blinn,
// with `lights` attenuated point lights.
model::Scene sphere_scene(int lights, int width = 1920, int height = 1080);
// (b) ~1M tiny triangles (≈ 2 pixels each) over the whole frame, Gouraud-shaded.
model::Scene tiny_triangles_scene(int width = 1920, int height = 1080);
// A diffuse-only version of the sphere (no specular, one light, no attenuation).
model::Scene diffuse_sphere_scene(int width = 1920, int height = 1080);

}  // namespace shadeproof::fast::bench
