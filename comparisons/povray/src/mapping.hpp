// The scene translated into POV-Ray's terms: the numbers the exporter writes and, for each
// term, how faithfully they express it. One function computes both, so the SDL and the
// classification cannot disagree.
#pragma once

#include "shadeproof/model/scene.hpp"
#include "shadeproof/povray/povray_backend.hpp"

#include <array>
#include <vector>

namespace shadeproof::povray::detail {

using model::Color;
using model::Vec3;

// light_source { position, color colour [parallel point_at] [fade_distance D fade_power p] }
struct PovLight {
  Vec3 position{0, 0, 0};
  bool parallel = false;
  Vec3 point_at{0, 0, 0};
  Color colour{0, 0, 0};
  bool fade = false;
  double fade_distance = 1, fade_power = 1;
};

// texture { pigment { rgbt <pigment, transmit> } finish { … } } [interior { ior }]
// With a checker texture the pigment is
//   checker rgbt <c0⊗pigment, transmit>, rgbt <c1⊗pigment, transmit>
//   scale s translate <ε·s, ε·s, ε·s>,  ε = 10⁻¹⁰
// (POV-Ray's checker takes floor(q + ε) at q = (P − t)/s, so t = ε·s gives floor(P/s) up to
// the rounding of q, PovrayTextureFacts.CheckerIsParityOfFloorsShiftedByEpsilon).
struct PovFinish {
  Color pigment{1, 1, 1};
  bool checker = false;
  std::array<Color, 2> checker_colors{Color{1, 1, 1}, Color{1, 1, 1}};  // c0, c1
  double checker_size = 1;
  double transmit = 0;
  Color ambient{0, 0, 0};   // finish ambient (colour); POV multiplies it by pigment and ambient_light
  double diffuse = 0;       // with brilliance 1
  Color emission{0, 0, 0};  // POV multiplies it by the pigment
  double phong = 0, phong_size = 1;
  double specular = 0, roughness = 1;
  double reflection = 0;
  double ior = 1;
  bool interior = false;
};

// |direction| = 1/(2·tan(fov_y/2)) of the camera (export_sdl.cpp), the length written.
double camera_direction_length(const model::Camera& camera);
// The longest direction written: beyond it (fov_y below about 1e-10°) POV-Ray's camera, whose
// tolerances are absolute (1e-10), is not trusted, and 1/(2·tan) overflows for fov_y of 1e-320.
constexpr double kMaxDirectionLength = 1e12;

struct Mapping {
  Color ambient_light{0, 0, 0};
  // camera_direction_length of the scene's camera; 1 where that is not expressible (a
  // camera term says so, and render() refuses the scene before exporting it).
  double direction_length = 1;
  std::vector<PovLight> lights;
  std::vector<PovFinish> finishes;  // parallel to scene.materials
  bool environment_sphere = false;  // secondary rays see an enclosing no_image sphere
  double environment_radius = 1;
  Vec3 environment_center{0, 0, 0};
  std::vector<TermClass> terms;
};

Mapping map_scene(const model::Scene& scene);

}  // namespace shadeproof::povray::detail
