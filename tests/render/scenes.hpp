// Small scenes built in C++ for the renderer's tests.
//
// The standard camera: eye (0, 0, 4) looking at the origin, fov_y = 90° (t = 1), W = H = 32.
// A point (X, Y, 0) of the plane z = 0 (w = 4) projects to sx = 16 + 4X, sy = 16 − 4Y, so
// coordinates on multiples of 1/64 land exactly on the 1/256-pixel snapping grid.
#pragma once

#include "shadeproof/model/scene.hpp"
#include "shadeproof/render/reference_renderer.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace shadeproof::reference::testing {

inline model::Scene base_scene(int size = 32) {
  model::Scene s;
  s.name = "test";
  s.path = "test.json";
  s.camera.eye = {0, 0, 4};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_deg = 90;
  s.camera.width = size;
  s.camera.height = size;
  s.camera.near_plane = 0.5;
  s.camera.far_plane = 100;
  model::Material m;
  m.diffuse = {0.5, 0.25, 0.75};
  s.materials.push_back(m);
  model::Light l;
  l.type = model::LightType::directional;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  return s;
}

inline model::Object triangle_object(const model::Vec3& p0, const model::Vec3& p1,
                                     const model::Vec3& p2) {
  model::Object o;
  o.name = "triangle";
  o.source = "test";
  o.mesh.positions = {p0, p1, p2};
  o.mesh.triangles = {{0u, 1u, 2u}};
  o.normals = model::NormalSource::face;
  o.shading = model::Shading::flat;
  return o;
}

// A UV sphere of radius r: poles (0, ±r, 0), `stacks` rings, `slices` around, analytic
// normals p/r, triangles counter-clockwise seen from outside.
inline model::Mesh test_sphere(double r, int stacks, int slices) {
  model::Mesh m;
  const double pi = 3.14159265358979323846;
  m.positions.push_back({0, r, 0});
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double theta = pi * i / stacks, phi = 2 * pi * j / slices;
      m.positions.push_back({r * std::sin(theta) * std::cos(phi), r * std::cos(theta),
                             -r * std::sin(theta) * std::sin(phi)});
    }
  m.positions.push_back({0, -r, 0});
  const auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
  };
  const auto last = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int j = 0; j < slices; ++j) {
    m.triangles.push_back({0u, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    m.triangles.push_back({ring(stacks - 1, j), last, ring(stacks - 1, j + 1)});
  }
  for (const auto& p : m.positions) m.analytic_normals.push_back(p / r);
  return m;
}

inline RenderOptions options(int bits, VisibilityRequest v = VisibilityRequest::raster,
                             int threads = 0) {
  RenderOptions o;
  o.precision_bits = bits;
  o.visibility = v;
  o.threads = threads;
  return o;
}

}  // namespace shadeproof::reference::testing
