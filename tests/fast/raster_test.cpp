// Coverage: the top-left rule, a fan covering every pixel exactly once, near-plane clipping,
// culling, thread-count determinism, and the scenes the rasterizer refuses.
#include "test_scenes.hpp"

#include "shadeproof/model/errors.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace shadeproof::fast::testing {
namespace {

using model::Vec3;

constexpr int kSize = 64;

model::Scene flat_white_scene() {
  model::Scene s = square_view_scene(kSize);
  model::Material m;
  m.emission = {1, 1, 1};
  s.materials.push_back(m);
  return s;
}

// One triangle at screen positions (pixels), alone in a scene.
model::Scene screen_triangle(const std::array<double, 6>& xy) {
  model::Scene s = flat_white_scene();
  std::vector<Vec3> p;
  for (int i = 0; i < 3; ++i) p.push_back(world_at_screen(xy[2 * i], xy[2 * i + 1], kSize));
  s.objects.push_back(mesh_object(p, {{0, 1, 2}}, model::Shading::flat));
  return s;
}

std::set<std::size_t> covered(const model::Image& image) {
  std::set<std::size_t> out;
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    if (image.coverage[i] != 0) out.insert(i);
  return out;
}

class RasterTest : public TargetTest {};

// Pixel centres on an edge belong to the triangle only on its top and left edges: the
// square [8.5, 24.5]² split along its diagonal covers columns and rows 8..23, and each of
// the two halves takes the diagonal's centres once.
TEST_P(RasterTest, TopLeftRuleOnASplitSquare) {
  const auto a = covered(render(screen_triangle({8.5, 8.5, 8.5, 24.5, 24.5, 8.5}), options()));
  const auto b = covered(render(screen_triangle({24.5, 8.5, 8.5, 24.5, 24.5, 24.5}), options()));
  std::set<std::size_t> expected;
  for (int y = 8; y < 24; ++y)
    for (int x = 8; x < 24; ++x) expected.insert(static_cast<std::size_t>(y * kSize + x));
  std::set<std::size_t> both;
  for (auto i : a) {
    EXPECT_FALSE(b.count(i)) << "pixel (" << i % kSize << ", " << i / kSize << ") twice";
    both.insert(i);
  }
  both.insert(b.begin(), b.end());
  EXPECT_EQ(both, expected);
  // The conventions' example: a left edge x = 8.5 and a top edge y = 8.5 are in.
  EXPECT_TRUE(a.count(8 * kSize + 8));
}

// A horizontal top edge through centres is in, the bottom edge through centres is out; a
// right edge through centres is out.
TEST_P(RasterTest, TopLeftRuleOnEdgeOrientations) {
  // Rectangle x ∈ [4.5, 6.5], y ∈ [2.5, 4.5] as two triangles drawn in one scene.
  model::Scene s = flat_white_scene();
  std::vector<Vec3> p = {world_at_screen(4.5, 2.5, kSize), world_at_screen(4.5, 4.5, kSize),
                         world_at_screen(6.5, 4.5, kSize), world_at_screen(6.5, 2.5, kSize)};
  s.objects.push_back(mesh_object(p, {{0, 1, 2}, {0, 2, 3}}, model::Shading::flat));
  const auto c = covered(render(s, options()));
  const std::set<std::size_t> expected = {2 * kSize + 4, 2 * kSize + 5, 3 * kSize + 4,
                                          3 * kSize + 5};
  EXPECT_EQ(c, expected);
}

// A fan of triangles around an interior point, with random (seeded) rim vertices off the
// pixel grid and on it: every pixel inside the polygon is covered by exactly one triangle.
TEST_P(RasterTest, FanCoversEachPixelExactlyOnce) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const int spokes = 13;
  const double cx = 31.5, cy = 30.5;  // the hub on a pixel centre
  std::vector<std::array<double, 2>> rim;
  for (int k = 0; k < spokes; ++k) {
    const double angle = 2 * M_PI * k / spokes;
    const double r = 26 + 4 * jitter(rng);
    double x = cx + r * std::cos(angle), y = cy + r * std::sin(angle);
    if (k % 3 == 0) {  // some rim vertices exactly on pixel centres
      x = std::floor(x) + 0.5;
      y = std::floor(y) + 0.5;
    }
    rim.push_back({x, y});
  }
  std::vector<int> count(kSize * kSize, 0);
  model::Scene all = flat_white_scene();
  std::vector<Vec3> positions = {world_at_screen(cx, cy, kSize)};
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (int k = 0; k < spokes; ++k) {
    const auto& a = rim[static_cast<std::size_t>(k)];
    const auto& b = rim[static_cast<std::size_t>((k + 1) % spokes)];
    positions.push_back(world_at_screen(a[0], a[1], kSize));
    triangles.push_back({0, static_cast<std::uint32_t>(k + 1),
                         static_cast<std::uint32_t>((k + 1) % spokes + 1)});
    for (auto i : covered(render(screen_triangle({cx, cy, a[0], a[1], b[0], b[1]}), options())))
      ++count[i];
  }
  all.objects.push_back(mesh_object(positions, triangles, model::Shading::flat));
  const model::Image image = render(all, options());
  int inside = 0;
  for (std::size_t i = 0; i < count.size(); ++i) {
    EXPECT_LE(count[i], 1) << "pixel (" << i % kSize << ", " << i / kSize << ")";
    EXPECT_EQ(image.coverage[i] != 0, count[i] == 1)
        << "pixel (" << i % kSize << ", " << i / kSize << ")";
    inside += count[i];
  }
  // The polygon has area ≈ π·26²·sin(2π/13)/(2π/13) ≈ 2.0e3 pixels.
  EXPECT_GT(inside, 1800);
  EXPECT_LT(inside, 2300);
}

// A floor triangle reaching behind the eye: clipped at the near plane before any division.
// Every pixel whose centre ray meets the triangle (away from its edges) is covered, with
// the depth of the hit along the view direction.
TEST_P(RasterTest, NearPlaneCrossing) {
  model::Scene s = flat_white_scene();
  s.camera.eye = {0, 0, 0};
  s.camera.target = {0, 0, -1};
  s.camera.near_plane = 0.5;
  const Vec3 v0(-30, -1, 10), v1(30, -1, 10), v2(0, -1, -60);  // v0, v1 behind the eye
  s.objects.push_back(mesh_object({v0, v1, v2}, {{0, 1, 2}}, model::Shading::flat));
  Log log;
  const model::Image image = render(s, options(), &log);
  EXPECT_EQ(log.clipped_triangles, 1u);
  const double t = std::tan(M_PI / 4);
  int checked = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Vec3 d(((2 * (x + 0.5) / kSize) - 1) * t, (1 - 2 * (y + 0.5) / kSize) * t, -1);
      const std::size_t i = image.index(x, y);
      if (d.y() >= 0) {
        EXPECT_EQ(image.coverage[i], 0.0f);
        continue;
      }
      const Vec3 hit = d * (-1 / d.y());  // on y = −1; depth along forward = hit distance in −z
      // Inside the triangle in the xz plane, with a margin of 1e-3 of the scene's size.
      auto side = [&](const Vec3& a, const Vec3& b) {
        return (b.x() - a.x()) * (hit.z() - a.z()) - (b.z() - a.z()) * (hit.x() - a.x());
      };
      const double s0 = side(v0, v1), s1 = side(v1, v2), s2 = side(v2, v0);
      const double depth = -hit.z();
      const bool in = (s0 > 0.1 && s1 > 0.1 && s2 > 0.1) || (s0 < -0.1 && s1 < -0.1 && s2 < -0.1);
      const bool out = (std::min({s0, s1, s2}) < -0.1 && std::max({s0, s1, s2}) > 0.1);
      if (in && depth >= s.camera.near_plane * 1.01 && depth < s.camera.far_plane) {
        ASSERT_EQ(image.coverage[i], 1.0f) << "pixel (" << x << ", " << y << ")";
        // The depth is that of the plane through the snapped vertices: moving a vertex by up
        // to 1/512 pixel changes w = f/(sy − H/2) (f = H/2 pixels here) by about w²/(512 f);
        // four times that, plus float rounding.
        const double f = kSize / 2.0;
        EXPECT_NEAR(image.depth[i], depth, 4 * depth * depth / (512 * f) + 1e-5 * depth);
        ++checked;
      } else if (out) {
        EXPECT_EQ(image.coverage[i], 0.0f) << "pixel (" << x << ", " << y << ")";
      }
    }
  EXPECT_GT(checked, 500);
}

TEST_P(RasterTest, BackFaceCullingAndZeroArea) {
  model::Scene s = screen_triangle({8, 8, 8, 40, 40, 8});  // counter-clockwise as viewed: A < 0
  s.objects[0].cull = model::Cull::front;
  Log log;
  EXPECT_TRUE(covered(render(s, options(), &log)).empty());
  EXPECT_EQ(log.culled_triangles, 1u);
  s.objects[0].cull = model::Cull::back;
  EXPECT_FALSE(covered(render(s, options())).empty());
  model::Scene line = screen_triangle({8, 8, 20, 20, 32, 32});
  render(line, options(), &log);
  EXPECT_EQ(log.zero_area_triangles, 1u);
  EXPECT_EQ(log.covered_pixels, 0u);
}

// On equal depth the lower primitive id wins, whatever the drawing order.
TEST_P(RasterTest, EqualDepthLowerIdWins) {
  model::Scene s = flat_white_scene();
  std::vector<Vec3> p = {world_at_screen(4, 4, kSize), world_at_screen(4, 60, kSize),
                         world_at_screen(60, 4, kSize)};
  s.objects.push_back(mesh_object(p, {{0, 1, 2}, {0, 1, 2}}, model::Shading::flat));
  const model::Image image = render(s, options());
  EXPECT_EQ(image.id[image.index(10, 10)], 1u);
}

// A plastic material (Blinn n = 20) and one point light in front of the screen plane.
void add_plastic_and_light(model::Scene& s) {
  model::Material m;
  m.diffuse = {0.7, 0.5, 0.3};
  m.specular = {0.3, 0.3, 0.3};
  m.shininess = 20;
  s.materials.push_back(m);
  model::Light light;
  light.position = {0.3, 0.4, 1.5};
  s.lights.push_back(light);
}

// Identical pixels for any thread count (a scene spanning many tiles, Phong-shaded).
TEST_P(RasterTest, ThreadCountDoesNotChangePixels) {
  model::Scene s = square_view_scene(200);
  add_plastic_and_light(s);
  s.lights[0].attenuation.form = model::AttenuationForm::inverse_square;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2), z(-0.5, 0.2);
  std::vector<Vec3> p;
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (std::uint32_t k = 0; k < 60; ++k) {
    const Vec3 c(u(rng), u(rng), z(rng));
    for (int j = 0; j < 3; ++j) p.push_back(c + Vec3(0.4 * u(rng), 0.4 * u(rng), 0.1 * u(rng)));
    tris.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  s.objects.push_back(mesh_object(p, tris));
  Options one = options(), two = options();
  one.threads = 1;
  two.threads = 2;
  const model::Image a = render(s, one), b = render(s, two);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.b, b.b);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_GT(covered(a).size(), 1000u);
}

// A grid of two triangles per cell, cells_x × cells_y cells over the screen rectangle
// [0, width] × [0, height] of square_view_scene(size), z = 0.
std::pair<std::vector<Vec3>, std::vector<std::array<std::uint32_t, 3>>> screen_grid(
    int cells_x, int cells_y, double width, double height, int size) {
  std::vector<Vec3> p;
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (int y = 0; y <= cells_y; ++y)
    for (int x = 0; x <= cells_x; ++x)
      p.push_back(world_at_screen(width * x / cells_x, height * y / cells_y, size));
  auto at = [&](int x, int y) { return static_cast<std::uint32_t>(y * (cells_x + 1) + x); };
  for (int y = 0; y < cells_y; ++y)
    for (int x = 0; x < cells_x; ++x) {
      tris.push_back({at(x, y), at(x, y + 1), at(x + 1, y)});
      tris.push_back({at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)});
    }
  return {p, tris};
}
// Over the whole of square_view_scene(size).
std::pair<std::vector<Vec3>, std::vector<std::array<std::uint32_t, 3>>> screen_grid(int cells,
                                                                                 int size) {
  return screen_grid(cells, cells, size, size, size);
}

// Set-up and binning run in parallel over chunks of thousands of triangles; bins must still
// list triangles in ascending id. Two identical copies of a grid of ~1-pixel triangles, the
// second in later chunks: at equal depth the first copy's (lower) ids win every pixel, on
// one thread and on two.
TEST_P(RasterTest, ChunkedSetUpKeepsPrimitiveOrder) {
  constexpr int kCells = 100, kGridSize = 128;  // 20000 triangles per copy
  model::Scene s = square_view_scene(kGridSize);
  model::Material m;
  m.emission = {1, 1, 1};
  s.materials.push_back(m);
  auto [p, tris] = screen_grid(kCells, kGridSize);
  const auto copy = tris.size();
  for (std::size_t t = 0; t < copy; ++t) tris.push_back(tris[t]);
  s.objects.push_back(mesh_object(p, tris, model::Shading::flat));
  for (int threads : {1, 2}) {
    Options o = options();
    o.threads = threads;
    const model::Image image = render(s, o);
    std::size_t covered_pixels = 0;
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
      if (image.id[i] == 0) continue;
      ++covered_pixels;
      ASSERT_LE(image.id[i], copy) << "pixel " << i << " on " << threads << " thread(s)";
    }
    EXPECT_EQ(covered_pixels, image.pixel_count());  // the grid covers the whole image
  }
}

// A Renderer keeps its buffers between frames: frames of other scenes in between (more and
// fewer triangles, other shading, another size) leave no trace in the next one.
TEST_P(RasterTest, ReusedRendererGivesFreshImages) {
  model::Scene phong = square_view_scene(96);
  add_plastic_and_light(phong);
  {
    auto [p, tris] = screen_grid(6, 96);
    for (auto& v : p) v.z() = 0.1 * std::sin(3 * v.x()) * std::cos(2 * v.y());
    phong.objects.push_back(mesh_object(p, tris));
  }
  model::Scene gouraud = square_view_scene(160);
  add_plastic_and_light(gouraud);
  {
    auto [p, tris] = screen_grid(40, 160);
    for (auto& v : p) v.z() = -0.2 * v.x() * v.y();
    gouraud.objects.push_back(mesh_object(p, tris, model::Shading::gouraud));
    gouraud.objects.back().cull = model::Cull::back;
  }
  auto expect_same = [](const model::Image& a, const model::Image& b, const char* what) {
    ASSERT_EQ(a.width, b.width) << what;
    EXPECT_EQ(a.r, b.r) << what;
    EXPECT_EQ(a.g, b.g) << what;
    EXPECT_EQ(a.b, b.b) << what;
    EXPECT_EQ(a.coverage, b.coverage) << what;
    EXPECT_EQ(a.id, b.id) << what;
    EXPECT_EQ(a.depth, b.depth) << what;
  };
  const model::Image fresh_phong = render(phong, options());
  const model::Image fresh_gouraud = render(gouraud, options());
  EXPECT_GT(covered(fresh_phong).size(), 5000u);
  EXPECT_GT(covered(fresh_gouraud).size(), 10000u);
  Renderer renderer;
  model::Image image;
  renderer.render_into(phong, options(), image);
  expect_same(image, fresh_phong, "first frame");
  renderer.render_into(gouraud, options(), image);
  expect_same(image, fresh_gouraud, "larger scene after a smaller one");
  renderer.render_into(phong, options(), image);
  expect_same(image, fresh_phong, "smaller scene after a larger one");
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(RasterTest);

// The store runs behind the tile passes (a thread's finished tile goes to the image a few rows
// at a time while its next tile is rendered): every row of every tile must still arrive, once
// — partial tiles at the right and bottom, rows that start off a vector boundary (width 200),
// tiles that no triangle touches (the strip covers tile columns 0 and 1 only), the last tile
// of each thread's range.
TEST_P(RasterTest, EveryTileRowReachesTheImage) {
  constexpr int kImage = 200, kStrip = 70, kCellsX = 10, kCellsY = 40;
  model::Scene s = square_view_scene(kImage);
  s.background = {0.125, 0.25, 0.375};
  model::Material m;
  m.emission = {0.75, 0.5, 0.25};
  s.materials.push_back(m);
  auto [p, tris] = screen_grid(kCellsX, kCellsY, kStrip, kImage, kImage);
  const auto triangles = static_cast<std::uint32_t>(tris.size());
  s.objects.push_back(mesh_object(p, tris, model::Shading::flat));
  for (int threads : {1, 2}) {
    Options o = options();
    o.threads = threads;
    const model::Image image = render(s, o);
    ASSERT_EQ(image.pixel_count(), static_cast<std::size_t>(kImage) * kImage);
    for (int y = 0; y < kImage; ++y)
      for (int x = 0; x < kImage; ++x) {
        const std::size_t i = image.index(x, y);
        const bool inside = x < kStrip;  // centres x + 0.5 on either side of the strip's edge
        const auto where = ::testing::Message() << "pixel (" << x << ", " << y << ") on "
                                                << threads << " thread(s)";
        if (inside) {
          ASSERT_GE(image.id[i], 1u) << where;
          ASSERT_LE(image.id[i], triangles) << where;
          ASSERT_EQ(image.coverage[i], 1.0f) << where;
          ASSERT_EQ(image.r[i], 0.75f) << where;
          ASSERT_EQ(image.g[i], 0.5f) << where;
          ASSERT_EQ(image.b[i], 0.25f) << where;
          ASSERT_NEAR(image.depth[i], 1.0f, 1e-6f) << where;  // the plane z = 0, 1 from the eye
        } else {
          ASSERT_EQ(image.id[i], 0u) << where;
          ASSERT_EQ(image.coverage[i], 0.0f) << where;
          ASSERT_EQ(image.r[i], 0.125f) << where;
          ASSERT_EQ(image.g[i], 0.25f) << where;
          ASSERT_EQ(image.b[i], 0.375f) << where;
          ASSERT_EQ(image.depth[i], std::numeric_limits<float>::infinity()) << where;
        }
      }
  }
}

TEST(NotExpressible, AnalyticSphereAndTraceAreRefused) {
  model::Scene s = flat_white_scene();
  model::Object sphere;
  sphere.kind = model::ObjectKind::sphere;
  sphere.source = "sphere";
  s.objects.push_back(sphere);
  try {
    render(s, Options{});
    FAIL() << "a sphere scene was rendered";
  } catch (const model::NotExpressible& e) {
    EXPECT_NE(std::string(e.what()).find("analytic sphere"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/objects/0"), std::string::npos) << e.what();
  }
  model::Scene traced = flat_white_scene();
  traced.trace = true;
  EXPECT_THROW(render(traced, Options{}), model::NotExpressible);
}

TEST(Targets, ScalarFallbackIsAlwaysSupportedAndLast) {
  const auto targets = supported_targets();
  ASSERT_FALSE(targets.empty());
  EXPECT_EQ(targets.back(), Target::scalar);
}

}  // namespace
}  // namespace shadeproof::fast::testing
