// build_geometry: world-space meshes (model::world_mesh, in double) turned into eye space and
// rounded to float32 once, one unshared corner per vertex so that every triangle carries its
// own primitive id and, for flat shading, its face normal.
#include "geometry.hpp"

#include "shadeproof/mesa/faults.hpp"

#include "shadeproof/model/world_mesh.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace shadeproof::mesa::detail {
namespace {

using model::Vec3;

void store(float* out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(v[k]);
}

// The view-plane point of eye-space p at its depth that projects onto the snapped grid point
// X = floor(256·sx + ½), Y = floor(256·sy + ½) of docs/conventions.md (sx, sy in pixels, y
// down); p itself when it is nearer than the near plane.
Vec3 snapped(const Vec3& p, const model::Camera& camera, double t, double a) {
  const double w = -p.z();
  if (!(w >= camera.near_plane)) return p;
  const double W = camera.width, H = camera.height;
  const double sx = (1.0 + p.x() / (w * t * a)) * W / 2;
  const double sy = (1.0 - p.y() / (w * t)) * H / 2;
  const double X = std::floor(256.0 * sx + 0.5) / 256.0;
  const double Y = std::floor(256.0 * sy + 0.5) / 256.0;
  return {(2.0 * X / W - 1.0) * w * t * a, (1.0 - 2.0 * Y / H) * w * t, p.z()};
}

void append_object(const model::Scene& scene, std::size_t index, Geometry& g) {
  const model::Object& object = scene.objects[index];
  const model::WorldMesh world = model::world_mesh(object);
  const bool flat = object.shading == model::Shading::flat;
  const std::uint32_t first_id = model::first_primitive_id(scene, index);
  for (std::size_t t = 0; t < world.triangles.size(); ++t) {
    const auto& tri = world.triangles[t];
    const Vec3 face = model::face_normal(world.positions[tri[0]], world.positions[tri[1]],
                                         world.positions[tri[2]]);
    const std::uint32_t id_plus_one = first_id + static_cast<std::uint32_t>(t) + 1;
    for (int k = 0; k < 3; ++k) {
      Vertex v;
      const Vec3 p = g.world_to_eye * (world.positions[tri[k]] - g.eye);
      store(v.position, p);
      store(v.raster, snapped(p, scene.camera, g.tan_half_fov, g.aspect));
      const Vec3 n = flat || world.corner_normals.empty() ? face : world.corner_normals[t][k];
      store(v.normal, g.world_to_eye * n);
      v.id_parts[0] = static_cast<float>(id_plus_one % 4096u);
      v.id_parts[1] = static_cast<float>(id_plus_one / 4096u);
      g.vertices.push_back(v);
    }
  }
}

EyeLight eye_light(const model::Light& light, const Geometry& g) {
  EyeLight out{};
  if (light.type == model::LightType::point) {
    store(out.position, g.world_to_eye * (light.position - g.eye));
    out.position[3] = 1.0f;
  } else {
    store(out.position, (g.world_to_eye * -light.direction).normalized());
    out.position[3] = 0.0f;
  }
  store(out.ambient, light.ambient);
  store(out.diffuse, light.diffuse);
  store(out.specular, light.specular);
  const model::Attenuation& a = light.attenuation;
  const bool point = light.type == model::LightType::point;
  const bool attenuated = point && !faults::attenuation_dropped();
  switch (attenuated ? a.form : model::AttenuationForm::none) {
    case model::AttenuationForm::none: out.attenuation[0] = 1.0f; break;
    case model::AttenuationForm::inverse_square: out.attenuation[2] = 1.0f; break;
    case model::AttenuationForm::polynomial:
      out.attenuation[0] = static_cast<float>(a.k0);
      out.attenuation[1] = static_cast<float>(a.k1);
      out.attenuation[2] = static_cast<float>(a.k2);
      out.attenuation[3] = a.clamp ? 1.0f : 0.0f;
      break;
  }
  return out;
}

}  // namespace

Geometry build_geometry(const model::Scene& scene, const std::vector<Program>& programs) {
  Geometry g;
  const model::Camera& camera = scene.camera;
  // docs/conventions.md, "Camera and pixels".
  const Vec3 forward = (camera.target - camera.eye).normalized();
  const Vec3 right = forward.cross(camera.up).normalized();
  const Vec3 up = right.cross(forward);
  g.world_to_eye.row(0) = right.transpose();
  g.world_to_eye.row(1) = up.transpose();
  g.world_to_eye.row(2) = -forward.transpose();
  g.eye = camera.eye;

  const double t = std::tan(camera.fov_y_deg * std::numbers::pi / 360.0);
  const double a = static_cast<double>(camera.width) / camera.height;
  g.tan_half_fov = t;
  g.aspect = a;
  const double n = camera.near_plane, f = camera.far_plane;
  g.projection = {1.0 / (t * a), 0, 0, 0,  //
                  0, -1.0 / t, 0, 0,       //
                  0, 0, -(f + n) / (f - n), -1,
                  0, 0, -2.0 * f * n / (f - n), 0};

  for (const model::Light& light : scene.lights) g.lights.push_back(eye_light(light, g));
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].kind != model::ObjectKind::mesh) continue;
    Draw draw;
    draw.object = i;
    draw.program = programs[i];
    draw.first = g.vertices.size();
    append_object(scene, i, g);
    draw.count = g.vertices.size() - draw.first;
    g.draws.push_back(draw);
  }
  return g;
}

}  // namespace shadeproof::mesa::detail
