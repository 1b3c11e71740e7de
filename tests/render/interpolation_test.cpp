// Screen and perspective interpolation of Gouraud colours, clipping's composition of
// barycentrics, vertex normals per weighting, and the guard band, zero-area and far rules.
#include "scenes.hpp"
#include "world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace shadeproof::reference {
namespace {

using testing::base_scene;
using testing::options;
using testing::triangle_object;
using LD = long double;

// Vertices on the snapping grid at three depths (standard camera, t = 1, W = H = 32):
// (−2,−2,0) w = 4 → (8,24); (1,−1,−4) w = 8 → (18,18); (−1,2,2) w = 2 → (8,0).
// File normals give each vertex its own N·L under the light along −z: I_k = Kd·n_k,z/|n_k|.
model::Scene tilted(model::Interpolation interpolation) {
  model::Scene s = base_scene();
  model::Object o = triangle_object({-2, -2, 0}, {1, -1, -4}, {-1, 2, 2});
  o.shading = model::Shading::gouraud;
  o.normals = model::NormalSource::file;
  o.interpolation = interpolation;
  o.mesh.file_normals = {{0, 0, 1}, {3, 0, 4}, {0, 4, 3}};
  s.objects.push_back(o);
  return s;
}

constexpr LD kW[3] = {4, 8, 2};
constexpr LD kSx[3] = {8, 18, 8}, kSy[3] = {24, 18, 0};
constexpr LD kNz[3] = {1, 0.8L, 0.6L};  // n_z/|n| of the file normals

// Screen barycentrics of the pixel centre (x+½, y+½) in the projected triangle.
std::array<LD, 3> screen_weights(int x, int y) {
  const LD px = x + 0.5L, py = y + 0.5L;
  const auto E = [&](int i, int j) {
    return (kSx[j] - kSx[i]) * (py - kSy[i]) - (kSy[j] - kSy[i]) * (px - kSx[i]);
  };
  const LD e0 = E(1, 2), e1 = E(2, 0), e2 = E(0, 1), a = e0 + e1 + e2;
  return {e0 / a, e1 / a, e2 / a};
}

void expect_ulps(float got, LD want, int ulps) {
  const float w = static_cast<float>(want);
  const float step = std::nextafter(std::abs(w), 1e30f) - std::abs(w);
  EXPECT_LE(std::abs(got - w), ulps * step) << "got " << got << " want " << double(want);
}

TEST(Interpolation, ScreenAndPerspectiveGouraud) {
  const model::Image screen = render(tilted(model::Interpolation::screen), options(113));
  const model::Image persp = render(tilted(model::Interpolation::perspective), options(113));
  const int pixels[][2] = {{10, 18}, {12, 12}, {9, 5}, {14, 17}, {9, 21}};
  for (const auto& p : pixels) {
    const auto b = screen_weights(p[0], p[1]);
    ASSERT_GT(std::min({b[0], b[1], b[2]}), 0) << p[0] << "," << p[1];
    const std::size_t i = screen.index(p[0], p[1]);
    ASSERT_EQ(screen.id[i], 1u);
    LD sum = 0;
    for (int k = 0; k < 3; ++k) sum += b[k] / kW[k];
    LD I_screen = 0, I_persp = 0;
    for (int k = 0; k < 3; ++k) {
      I_screen += b[k] * 0.5L * kNz[k];
      I_persp += (b[k] / kW[k]) / sum * 0.5L * kNz[k];
    }
    expect_ulps(screen.r[i], I_screen, 2);
    expect_ulps(persp.r[i], I_persp, 2);
    expect_ulps(persp.depth[i], 1 / sum, 2);  // w = 1/Σ(b_i/w_i)
    EXPECT_NE(screen.r[i], persp.r[i]);
  }
}

// Clipping composes barycentrics, so a Gouraud triangle cut by the near plane keeps the
// colours of the whole triangle: they match raycast (exact 3D barycentrics) away from edges.
TEST(Interpolation, ClippedGouraudKeepsTheOriginalAttributes) {
  model::Scene s = tilted(model::Interpolation::perspective);
  s.objects[0].mesh.positions[2] = {-1, 2, 3.9};  // w = 0.1 < near = 0.5
  RenderLog log;
  const model::Image raster = render(s, options(64), &log);
  ASSERT_EQ(log.clipped_triangles, 1u);
  const model::Image ray = render(s, options(64, VisibilityRequest::raycast));
  int compared = 0;
  for (int y = 1; y < 31; ++y)
    for (int x = 1; x < 31; ++x) {
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          interior &= raster.id[raster.index(x + dx, y + dy)] != 0 &&
                      ray.id[ray.index(x + dx, y + dy)] != 0;
      if (!interior) continue;
      ++compared;
      const std::size_t i = raster.index(x, y);
      EXPECT_NEAR(raster.r[i], ray.r[i], 1e-3f) << x << "," << y;
    }
  EXPECT_GT(compared, 30);
}

// Two faces sharing the vertex at the origin, in the plane pair z = 0 and x = 0: face A
// (area 2, normal +z, angle π/2 at the origin) and face B (area 1/2, normal +x, angle π/4).
// Face B's copy of the origin is a separate vertex at the same position: normals are shared
// by position value.
TEST(Interpolation, VertexNormalsPerWeighting) {
  model::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 0}, {0, 1, 0}, {0, 1, -1}};
  mesh.triangles = {{0u, 1u, 2u}, {3u, 5u, 4u}};
  using S = double;
  std::vector<Vec3<S>> world;
  for (const auto& p : mesh.positions) world.push_back(p);
  const auto check = [&](model::VertexWeighting weighting, double wa, double wb) {
    const auto n = vertex_normals<S>(mesh, world, weighting);
    const double len = std::hypot(wa, wb);
    for (std::size_t v : {0u, 3u}) {  // both copies of the origin
      EXPECT_NEAR(n[v].x(), wb / len, 1e-15);
      EXPECT_NEAR(n[v].y(), 0.0, 1e-15);
      EXPECT_NEAR(n[v].z(), wa / len, 1e-15);
    }
    EXPECT_NEAR(n[1].z(), 1.0, 1e-15);  // only face A
    EXPECT_NEAR(n[4].x(), 1.0, 1e-15);  // only face B
  };
  // Face B's unit normal: (p5 − p3) × (p4 − p3) = (0,1,−1) × (0,1,0) = (1, 0, 0).
  check(model::VertexWeighting::average, 1.0, 1.0);
  check(model::VertexWeighting::area, 4.0, 1.0);  // |cross| = 2·area
  check(model::VertexWeighting::angle, std::numbers::pi / 2, std::numbers::pi / 4);
}

TEST(Interpolation, GuardBandZeroAreaAndFarPlane) {
  model::Scene s = base_scene();
  // Vertex at w = 0.5 (the near plane) and x = 1e6: sx ≈ 1.6e7·… far outside 2²⁴/256.
  s.objects.push_back(triangle_object({-1, -1, 0}, {1e6, -1, 3.5}, {-1, 1, 0}));
  // Smaller than a snapping step: all three vertices snap to the same point.
  s.objects.push_back(triangle_object({0.01, 0.01, 0}, {0.0101, 0.01, 0}, {0.01, 0.0101, 0}));
  RenderLog log;
  render(s, options(64), &log);
  EXPECT_EQ(log.dropped_triangles, 1u);
  EXPECT_EQ(log.zero_area_triangles, 1u);
  EXPECT_EQ(log.covered_pixels, 0u);

  model::Scene far = base_scene();
  far.objects.push_back(triangle_object({-2, -2, 0}, {2, -2, 0}, {-2, 2, 0}));
  far.camera.far_plane = 3.999;  // the triangle lies at w = 4
  render(far, options(64), &log);
  EXPECT_EQ(log.covered_pixels, 0u);
  far.camera.far_plane = 4.0;  // near ≤ w ≤ far: covered
  render(far, options(64), &log);
  EXPECT_EQ(log.covered_pixels, 120u);
}

}  // namespace
}  // namespace shadeproof::reference
