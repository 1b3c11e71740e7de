// The checker texture (model::Texture, reference/render/src/texture.hpp): the cell colour c
// multiplies Ka, Kd and E, not Ks; cells by floor (negative coordinates included); evaluated at
// the surface point the pixel sees (perspective-correct even for screen interpolation); and
// points near a cell boundary counted. Expected values are computed here in long double.
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shadeproof::reference {
namespace {

using testing::base_scene;
using testing::options;
using LD = long double;

constexpr double kCell = 0.3;
const model::Color kC0{1.0, 0.5, 0.25}, kC1{0.2, 0.6, 0.9};

// A square at height z facing the eye (0, 0, 4), wider than the image, Phong shading with its
// face normal; one material with the checker and Ka, Kd, E and a Blinn Ks. For z = 0 and
// z = −4 (w = 4, 8) its corners (±16, ±16) project onto the 1/256-pixel grid, so the raster
// sees the exact plane.
model::Scene checker_scene(double z, model::Interpolation interpolation =
                                         model::Interpolation::perspective) {
  model::Scene s = base_scene();
  s.global_ambient = {1, 1, 1};
  model::Material& m = s.materials[0];
  m.ambient = {0.1, 0.2, 0.3};
  m.diffuse = {0.5, 0.25, 0.75};
  m.emission = {0.05, 0.0, 0.1};
  m.specular = {0.3, 0.3, 0.3};
  m.shininess = 4;
  m.specular_model = model::SpecularModel::blinn;
  m.texture.kind = model::TextureKind::checker;
  m.texture.colors = {kC0, kC1};
  m.texture.size = kCell;
  model::Object o;
  o.name = "square";
  o.source = "test";
  o.mesh.positions = {{-16, -16, z}, {16, -16, z}, {16, 16, z}, {-16, 16, z}};
  o.mesh.triangles = {{0u, 1u, 2u}, {0u, 2u, 3u}};
  o.normals = model::NormalSource::face;
  o.shading = model::Shading::phong;
  o.interpolation = interpolation;
  s.objects.push_back(o);
  return s;
}

// The point the centre of pixel (x, y) sees on the plane at height z (fov 90°, so t = 1).
void seen_point(int x, int y, LD z, LD& X, LD& Y) {
  const LD w = 4 - z;
  X = (2 * (x + 0.5L) / 32 - 1) * w;
  Y = (1 - 2 * (y + 0.5L) / 32) * w;
}

int cell_parity(LD X, LD Y, LD Z) {
  const LD sum = std::floor(X / kCell) + std::floor(Y / kCell) + std::floor(Z / kCell);
  return static_cast<int>(std::abs(std::fmod(sum, 2.0L)));
}

// Distance of X/s to the nearest integer.
LD edge_gap(LD X) {
  const LD u = X / kCell;
  return std::abs(u - std::round(u));
}

// I = c⊗(E + Ka⊗Ia + Kd·max(N·L, 0)) + Ks·max(N·H, 0)ⁿ: light along −z (L = +z), Ia = 1.
LD expected(int x, int y, LD z, int channel, int* parity = nullptr) {
  LD X, Y;
  seen_point(x, y, z, X, Y);
  const int p = cell_parity(X, Y, z);
  if (parity) *parity = p;
  const model::Color& c = p == 0 ? kC0 : kC1;
  const LD Ka[3] = {0.1L, 0.2L, 0.3L}, Kd[3] = {0.5L, 0.25L, 0.75L}, E[3] = {0.05L, 0, 0.1L};
  const LD vx = -X, vy = -Y, vz = 4 - z, vn = std::sqrt(vx * vx + vy * vy + vz * vz);
  const LD hx = vx / vn, hy = vy / vn, hz = vz / vn + 1;
  const LD NoH = hz / std::sqrt(hx * hx + hy * hy + hz * hz);
  // The scene's numbers are doubles: 0.1 etc. enter as the doubles nearest to them.
  const LD ka = static_cast<double>(Ka[channel]), kd = static_cast<double>(Kd[channel]);
  const LD e = static_cast<double>(E[channel]);
  return static_cast<LD>(c[channel]) * (e + ka + kd) + 0.3L * std::pow(NoH, LD(4));
}

class CheckerTexture : public ::testing::TestWithParam<VisibilityRequest> {};

TEST_P(CheckerTexture, CellColourMultipliesAmbientDiffuseEmissionNotSpecular) {
  const LD z = -4;  // −4/0.3 = −13.3: a third of a cell from any z boundary
  RenderLog log;
  const model::Image image = render(checker_scene(-4), options(113, GetParam()), &log);
  int seen[2] = {0, 0}, negative_x_cells = 0, checked = 0;
  double worst = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      LD X, Y;
      seen_point(x, y, z, X, Y);
      // Only points clearly inside a cell are compared (none is excluded, as checked below).
      if (edge_gap(X) < 1e-6L || edge_gap(Y) < 1e-6L) continue;
      const std::size_t i = image.index(x, y);
      const float got[3] = {image.r[i], image.g[i], image.b[i]};
      int parity = 0;
      for (int c = 0; c < 3; ++c) {
        const LD want = expected(x, y, z, c, &parity);
        worst = std::max(worst, static_cast<double>(std::abs(got[c] - want) / want));
      }
      ++seen[parity];
      if (X < 0) negative_x_cells += parity;
      ++checked;
    }
  EXPECT_EQ(checked, 32 * 32);
  EXPECT_LE(worst, 1.2e-7);  // one float32 rounding of the stored value (2⁻²⁴ ≈ 6e-8), twice
  EXPECT_GT(seen[0], 100);
  EXPECT_GT(seen[1], 100);
  EXPECT_GT(negative_x_cells, 50);
  EXPECT_EQ(log.texture_boundary_pixels, 0u);
}

// A plane lying on a cell boundary (z = 0): every point is within any distance of it, so
// every covered pixel is counted as ambiguous.
TEST_P(CheckerTexture, PointsOnACellBoundaryAreCounted) {
  RenderLog log;
  render(checker_scene(0.0), options(53, GetParam()), &log);
  EXPECT_EQ(log.covered_pixels, 32u * 32u);
  EXPECT_EQ(log.texture_boundary_pixels, 32u * 32u);
}

INSTANTIATE_TEST_SUITE_P(Visibility, CheckerTexture,
                         ::testing::Values(VisibilityRequest::raster, VisibilityRequest::raycast));

// Screen interpolation moves the lit point, not the texture's: on a floor receding from the eye
// seen with ambient light only (I = c⊗Ka), screen and perspective interpolation give the same
// image.
TEST(CheckerTextureRaster, ScreenInterpolationEvaluatesAtThePerspectivePoint) {
  auto tilted = [](model::Interpolation interpolation) {
    model::Scene s = checker_scene(-4, interpolation);
    s.lights.clear();
    s.materials[0].diffuse = {0, 0, 0};
    s.materials[0].specular = {0, 0, 0};
    s.materials[0].emission = {0, 0, 0};
    s.materials[0].texture.size = 0.25;
    auto& p = s.objects[0].mesh.positions;
    // y = −1.125: 4.5 cells below 0, mid-cell.
    p = {{-6, -1.125, -20}, {6, -1.125, -20}, {6, -1.125, 2}, {-6, -1.125, 2}};
    return s;
  };
  const model::Image a = render(tilted(model::Interpolation::perspective), options(53));
  const model::Image b = render(tilted(model::Interpolation::screen), options(53));
  int covered = 0, both[2] = {0, 0};
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    ASSERT_EQ(a.r[i], b.r[i]) << "pixel " << i;
    ASSERT_EQ(a.b[i], b.b[i]) << "pixel " << i;
    if (a.coverage[i] == 0) continue;
    ++covered;
    both[a.r[i] > 0.05f ? 0 : 1] += 1;  // Ka.x = 0.1: c0.x·0.1 = 0.1, c1.x·0.1 = 0.02
  }
  EXPECT_GT(covered, 200);
  EXPECT_GT(both[0], 50);
  EXPECT_GT(both[1], 50);
}

}  // namespace
}  // namespace shadeproof::reference
