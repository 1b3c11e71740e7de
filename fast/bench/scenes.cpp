// Benchmark scenes: a tessellated sphere seen close up and a fine grid of tiny triangles.
#include "scenes.hpp"

#include <cmath>

namespace shadeproof::fast::bench {
namespace {

using model::Vec3;

model::Scene base_scene(int width, int height) {
  model::Scene s;
  s.path = "bench";
  s.name = "bench";
  s.camera.eye = {0, 0, 3};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_deg = 40;
  s.camera.width = width;
  s.camera.height = height;
  s.global_ambient = {0.05, 0.05, 0.05};
  return s;
}

// A UV sphere: `rings` × `segments` quads as two triangles each, analytic normals.
model::Object uv_sphere(int rings, int segments, double radius) {
  model::Object o;
  o.name = "sphere";
  o.source = "uv_sphere";
  o.cull = model::Cull::back;
  o.normals = model::NormalSource::analytic;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k <= segments; ++k) {
      const double theta = M_PI * r / rings, phi = 2 * M_PI * k / segments;
      const Vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      o.mesh.positions.push_back(radius * n);
      o.mesh.analytic_normals.push_back(n);
    }
  auto at = [&](int r, int k) { return static_cast<std::uint32_t>(r * (segments + 1) + k); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      o.mesh.triangles.push_back({at(r, k), at(r, k + 1), at(r + 1, k)});
      o.mesh.triangles.push_back({at(r, k + 1), at(r + 1, k + 1), at(r + 1, k)});
    }
  return o;
}

}  // namespace

model::Scene sphere_scene(int lights, int width, int height) {
  model::Scene s = base_scene(width, height);
  // With fov 40° at distance 3 the half-height is 1.09; a sphere of radius 1.55 fills about
  // 90% of a 16:9 frame (its silhouette is cut by the top and bottom edges).
  s.objects.push_back(uv_sphere(64, 64, 1.55));  // 8192 triangles
  s.objects[0].cull = model::Cull::back;
  model::Material m;
  m.ambient = {0.2, 0.2, 0.2};
  m.diffuse = {0.6, 0.5, 0.4};
  m.specular = {0.4, 0.4, 0.4};
  m.shininess = 40;
  m.specular_model = model::SpecularModel::blinn;
  s.materials.push_back(m);
  for (int i = 0; i < lights; ++i) {
    model::Light l;
    const double a = 2 * M_PI * i / lights;
    l.position = {3 * std::cos(a), 2 * std::sin(a), 3};
    l.diffuse = {0.5, 0.5, 0.5};
    l.attenuation = {model::AttenuationForm::polynomial, 1, 0.05, 0.02, false};
    s.lights.push_back(l);
  }
  return s;
}

model::Scene diffuse_sphere_scene(int width, int height) {
  model::Scene s = sphere_scene(1, width, height);
  s.materials[0].specular = {0, 0, 0};
  s.lights[0].attenuation = {};
  return s;
}

model::Scene tiny_triangles_scene(int width, int height) {
  model::Scene s = base_scene(width, height);
  const double half_h = 3 * std::tan(20 * M_PI / 180), half_w = half_h * width / height;
  const int nx = 1000, ny = 520;  // 2·1000·520 = 1.04M triangles of ≈ 2 pixels
  model::Object o;
  o.name = "grid";
  o.source = "plane";
  o.shading = model::Shading::gouraud;
  o.normals = model::NormalSource::file;
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x) {
      o.mesh.positions.push_back({-half_w + 2 * half_w * x / nx, -half_h + 2 * half_h * y / ny,
                                  0.1 * std::sin(0.05 * x) * std::cos(0.07 * y)});
      o.mesh.file_normals.push_back(Vec3(0.1 * std::sin(0.3 * x), 0.1 * std::cos(0.2 * y), 1)
                                        .normalized());
    }
  auto at = [&](int x, int y) { return static_cast<std::uint32_t>(y * (nx + 1) + x); };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      o.mesh.triangles.push_back({at(x, y), at(x + 1, y), at(x, y + 1)});
      o.mesh.triangles.push_back({at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)});
    }
  s.objects.push_back(std::move(o));
  model::Material m;
  m.diffuse = {0.7, 0.6, 0.5};
  m.specular = {0.3, 0.3, 0.3};
  m.shininess = 20;
  s.materials.push_back(m);
  model::Light l;
  l.position = {1, 1, 3};
  s.lights.push_back(l);
  return s;
}

}  // namespace shadeproof::fast::bench
