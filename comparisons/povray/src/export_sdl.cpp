// export_sdl: the scene as POV-Ray 3.7 SDL, every value written (no POV-Ray default used).
//
// Camera: POV-Ray's perspective ray through pixel (i, j) is
//   direction + ((i+½)/W − ½)·right + (½ − (j+½)/H)·up        (verified: CameraRaysMatch…)
// and look_at turns direction, right and up onto (target − eye), sky × direction, keeping
// their lengths; a `right` opposite to up × direction makes the frame right-handed. With
// |right| = W/H, |up| = 1, |direction| = 1/(2·tan(fov_y/2)) that is our ray
//   forward + ((2(i+½)/W − 1)·t·W/H)·right + ((1 − 2(j+½)/H)·t)·up'   scaled by 1/(2t).
// `direction` is written instead of `angle` so no degree/tangent round trip enters.
#include "map_parts.hpp"
#include "sdl_text.hpp"
#include "shadeproof/model/world_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace shadeproof::povray {
namespace {

using detail::integer;
using detail::number;
using detail::vector3;

void write_camera(std::ostream& out, const model::Camera& camera, double direction_length) {
  const double aspect = static_cast<double>(camera.width) / camera.height;
  out << "camera {\n  perspective\n  location " << vector3(camera.eye) << "\n  right <"
      << number(-aspect) << ", 0, 0>\n  up <0, 1, 0>\n  direction <0, 0, "
      << number(direction_length) << ">\n  sky " << vector3(camera.up)
      << "\n  look_at " << vector3(camera.target) << "\n}\n";
}

void write_light(std::ostream& out, const detail::PovLight& light) {
  out << "light_source {\n  " << vector3(light.position) << "\n  color rgb "
      << vector3(light.colour) << "\n";
  if (light.parallel) out << "  parallel\n  point_at " << vector3(light.point_at) << "\n";
  if (light.fade) {
    out << "  fade_distance " << number(light.fade_distance) << "\n  fade_power "
        << number(light.fade_power) << "\n";
  }
  out << "}\n";
}

std::string rgbt(const model::Vec3& colour, double transmit) {
  return "rgbt <" + number(colour.x()) + ", " + number(colour.y()) + ", " + number(colour.z()) +
         ", " + number(transmit) + ">";
}

void write_pigment(std::ostream& out, const detail::PovFinish& f) {
  if (!f.checker) {
    out << "    pigment { " << rgbt(f.pigment, f.transmit) << " }\n";
    return;
  }
  // POV-Ray's checker: floor(q + ε) at q = (P − t)/s, ε = 10⁻¹⁰; t = ε·s makes it
  // floor(P/s) (PovrayTextureFacts.CheckerIsParityOfFloorsShiftedByEpsilon).
  const double s = f.checker_size;
  out << "    pigment {\n      checker "
      << rgbt(f.checker_colors[0].cwiseProduct(f.pigment), f.transmit) << ", "
      << rgbt(f.checker_colors[1].cwiseProduct(f.pigment), f.transmit) << "\n      scale "
      << number(s) << "\n      translate " << vector3(model::Vec3::Constant(1e-10 * s))
      << "\n    }\n";
}

void write_texture(std::ostream& out, const detail::PovFinish& f) {
  out << "  texture {\n";
  write_pigment(out, f);
  out << "    finish {\n      ambient rgb " << vector3(f.ambient) << "\n      emission rgb "
      << vector3(f.emission) << "\n      diffuse " << number(f.diffuse)
      << "\n      brilliance 1\n      crand 0\n      phong " << number(f.phong)
      << "\n      phong_size " << number(f.phong_size) << "\n      specular "
      << number(f.specular) << "\n      roughness " << number(f.roughness)
      << "\n      metallic 0\n      reflection rgb " << vector3(model::Vec3::Constant(f.reflection))
      << "\n    }\n  }\n";
  if (f.interior) out << "  interior { ior " << number(f.ior) << " }\n";
}

void write_mesh(std::ostream& out, const model::Object& object, const detail::PovFinish& f) {
  const bool with_normals = object.shading == model::Shading::phong &&
                            object.normals != model::NormalSource::face;
  model::Object copy_for_normals = object;
  if (!with_normals) copy_for_normals.normals = model::NormalSource::face;
  const model::WorldMesh mesh = model::world_mesh(copy_for_normals);
  if (mesh.triangles.empty()) return;  // POV-Ray refuses an empty mesh2
  out << "mesh2 {\n  vertex_vectors {\n    " << integer(static_cast<long long>(mesh.positions.size()));
  for (const auto& p : mesh.positions) out << ",\n    " << vector3(p);
  out << "\n  }\n";
  if (with_normals) {
    out << "  normal_vectors {\n    " << integer(3 * static_cast<long long>(mesh.triangles.size()));
    for (const auto& corners : mesh.corner_normals)
      for (const auto& n : corners) out << ",\n    " << vector3(n);
    out << "\n  }\n";
  }
  out << "  face_indices {\n    " << integer(static_cast<long long>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles)
    out << ",\n    <" << integer(t[0]) << ", " << integer(t[1]) << ", " << integer(t[2]) << ">";
  out << "\n  }\n";
  if (with_normals) {
    out << "  normal_indices {\n    " << integer(static_cast<long long>(mesh.triangles.size()));
    for (long long t = 0; t < static_cast<long long>(mesh.triangles.size()); ++t)
      out << ",\n    <" << integer(3 * t) << ", " << integer(3 * t + 1) << ", "
          << integer(3 * t + 2) << ">";
    out << "\n  }\n";
  }
  write_texture(out, f);
  out << "  no_shadow\n}\n";
}

// One channel of env(d) as a POV-Ray function of the unit-sphere point (x, y, z) = d,
// divided by `scale` so it lies in [0, 1] (docs/conventions.md, "Environment terms").
std::string environment_channel(const model::Environment& e, int c, double scale) {
  const std::string n = integer(e.checker_cells);
  const std::string parity = "abs(mod(floor(" + n + "*atan2(z, x)/pi) + floor(" + n +
                             "*acos(min(max(y, -1), 1))/pi), 2))";
  const std::string below = "(" + number(e.ground[c] / scale) + " + " +
                            number((e.checker[c] - e.ground[c]) / scale) + "*" + parity + ")";
  const std::string above = "(" + number(e.horizon[c] / scale) + " + " +
                            number((e.zenith[c] - e.horizon[c]) / scale) + "*y)";
  return "select(y, " + below + ", " + above + ")";
}

void write_environment(std::ostream& out, const model::Scene& scene,
                       const detail::Mapping& mapping) {
  out << "sphere {\n  <0, 0, 0>, 1\n  texture {\n";
  const auto& e = scene.environment;
  const double top = std::max({e.zenith.maxCoeff(), e.horizon.maxCoeff(), e.ground.maxCoeff(),
                               e.checker.maxCoeff()});
  if (e.kind == model::EnvironmentKind::sky && top > 0) {
    // average of three pigments: each channel's colour_map ends at 3·top so the mean is env.
    out << "    pigment {\n      average\n      pigment_map {\n";
    for (int c = 0; c < 3; ++c) {
      model::Vec3 end = model::Vec3::Zero();
      end[c] = 3 * top;
      out << "        [1 function { " << environment_channel(e, c, top)
          << " } color_map { [0 rgb <0, 0, 0>] [1 rgb " << vector3(end) << "] }]\n";
    }
    out << "      }\n    }\n";
  } else {
    out << "    pigment { rgb <0, 0, 0> }\n";
  }
  out << "    finish { ambient rgb <0, 0, 0> emission rgb <1, 1, 1> diffuse 0 phong 0 "
         "specular 0 reflection rgb <0, 0, 0> }\n  }\n  scale "
      << number(mapping.environment_radius) << "\n  translate "
      << vector3(mapping.environment_center) << "\n  hollow\n  no_image\n  no_shadow\n}\n";
}

}  // namespace

std::string export_sdl(const model::Scene& scene) {
  const detail::Mapping mapping = detail::map_scene(scene);
  std::ostringstream out;
  out << "// Exported by shadeproof (docs/povray.md): every value explicit.\n"
      << "#version 3.7;\n"
      << "global_settings {\n  assumed_gamma 1.0\n  ambient_light rgb "
      << vector3(mapping.ambient_light) << "\n  max_trace_level "
      << integer(scene.max_trace_depth) << "\n  adc_bailout 0\n}\n";
  write_camera(out, scene.camera, mapping.direction_length);
  // Transmit 1: camera rays that miss everything get alpha 0 (+UA), which becomes coverage 0;
  // secondary rays never reach the background (the enclosing sphere catches them), so a
  // covered pixel's alpha is 1 even behind glass (PovrayFacts.AlphaIsCoverage...).
  out << "background { rgbt <" << number(scene.background[0]) << ", "
      << number(scene.background[1]) << ", " << number(scene.background[2]) << ", 1> }\n";
  for (const auto& light : mapping.lights) write_light(out, light);
  for (const auto& object : scene.objects) {
    const auto& finish = mapping.finishes[static_cast<std::size_t>(object.material)];
    if (object.kind == model::ObjectKind::sphere) {
      out << "sphere {\n  " << vector3(object.center) << ", " << number(object.radius) << "\n";
      write_texture(out, finish);
      out << "  no_shadow\n}\n";
    } else {
      write_mesh(out, object, finish);
    }
  }
  if (mapping.environment_sphere) write_environment(out, scene, mapping);
  return out.str();
}

}  // namespace shadeproof::povray
