// Raster coverage: the fill rule on a fan and on shared edges through pixel centres,
// culling, two_sided, the lower-id tie rule, and near-plane clipping.
#include "edges.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shadeproof::reference {
namespace {

using testing::base_scene;
using testing::options;
using testing::triangle_object;

// Snapped position of a plane-z=0 point under the standard camera: X = 256·(16 + 4x),
// Y = 256·(16 − 4y), exact for x, y on multiples of 1/64.
SnappedVertex snapped(double x, double y) {
  return {static_cast<std::int64_t>(256 * (16 + 4 * x)),
          static_cast<std::int64_t>(256 * (16 - 4 * y))};
}

// A fan of 8 triangles around C = (1/8, −1/8) (the centre of pixel (16,16)) with spokes along
// the row and the column of pixel centres through C, and others at odd slopes.
struct Fan {
  std::array<double, 2> c{0.125, -0.125};
  std::array<std::array<double, 2>, 8> rim{{{3, 0},
                                            {2.25, 2.25},
                                            {0, 3},
                                            {-2.5, 1.25},
                                            {-3, 0},
                                            {-1.0, -2.75},
                                            {0, -3},
                                            {2.75, -1.5}}};
  model::Vec3 centre() const { return {c[0], c[1], 0}; }
  model::Vec3 rim_point(int i) const { return {c[0] + rim[i % 8][0], c[1] + rim[i % 8][1], 0}; }
};

TEST(Coverage, FanCoversEveryInteriorCentreExactlyOnce) {
  const Fan fan;
  model::Scene all = base_scene();
  std::vector<int> count(32 * 32, 0);
  for (int i = 0; i < 8; ++i) {
    model::Scene one = base_scene();
    one.objects.push_back(triangle_object(fan.centre(), fan.rim_point(i), fan.rim_point(i + 1)));
    all.objects.push_back(one.objects.back());
    const model::Image img = render(one, options(64));
    for (std::size_t p = 0; p < img.pixel_count(); ++p) count[p] += img.id[p] != 0 ? 1 : 0;
  }
  // The expectation, from exact integers: interior centres (in some closed triangle and not
  // on the rim) are covered once; centres on the rim at most once.
  int interior = 0, on_spoke = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const SnappedVertex P = pixel_centre(x, y);
      bool in_closed = false, on_rim = false, spoke = false;
      for (int i = 0; i < 8; ++i) {
        const SnappedVertex c = snapped(fan.c[0], fan.c[1]);
        const auto a = fan.rim_point(i), b = fan.rim_point(i + 1);
        const SnappedVertex va = snapped(a.x(), a.y()), vb = snapped(b.x(), b.y());
        ASSERT_LT(signed_area(c, va, vb), 0);
        const std::int64_t e_rim = edge_function(va, vb, P), e_out = edge_function(c, va, P),
                           e_in = edge_function(vb, c, P);
        if (e_rim <= 0 && e_out <= 0 && e_in <= 0) {
          in_closed = true;
          on_rim |= e_rim == 0;
          spoke |= (e_out == 0 || e_in == 0) && e_rim < 0;
        }
      }
      const int n = count[static_cast<std::size_t>(y * 32 + x)];
      EXPECT_LE(n, 1) << "double coverage at " << x << "," << y;
      if (in_closed && !on_rim) {
        EXPECT_EQ(n, 1) << "hole at " << x << "," << y;
        ++interior;
        on_spoke += spoke ? 1 : 0;
      }
      if (!in_closed) {
        EXPECT_EQ(n, 0) << "outside covered at " << x << "," << y;
      }
    }
  EXPECT_GT(interior, 300);
  EXPECT_GE(on_spoke, 20);  // the row and column spokes run through pixel centres
  // The whole fan in one render covers exactly the union.
  const model::Image img = render(all, options(64));
  for (std::size_t p = 0; p < img.pixel_count(); ++p) EXPECT_EQ(img.id[p] != 0 ? 1 : 0, count[p]);
}

// Two triangles sharing a horizontal edge through the centres of row 16 (y = −1/8), and two
// sharing a vertical edge through the centres of column 16 (x = 1/8).
TEST(Coverage, SharedEdgesThroughCentresBelongToTheTopLeftOwner) {
  model::Scene h = base_scene();
  h.objects.push_back(triangle_object({-2, -0.125, 0}, {2, -0.125, 0}, {0, 2, 0}));   // above
  h.objects.push_back(triangle_object({-2, -0.125, 0}, {0, -2, 0}, {2, -0.125, 0}));  // below
  const model::Image hi = render(h, options(64));
  EXPECT_EQ(hi.id[hi.index(16, 16)], 2u);  // on the top edge of the lower triangle
  EXPECT_EQ(hi.id[hi.index(16, 15)], 1u);
  EXPECT_EQ(hi.id[hi.index(16, 17)], 2u);

  model::Scene v = base_scene();
  v.objects.push_back(triangle_object({0.125, -2, 0}, {0.125, 2, 0}, {-2, 0, 0}));  // left
  v.objects.push_back(triangle_object({0.125, -2, 0}, {2, 0, 0}, {0.125, 2, 0}));   // right
  const model::Image vi = render(v, options(64));
  EXPECT_EQ(vi.id[vi.index(16, 16)], 2u);  // on the left edge of the right triangle
  EXPECT_EQ(vi.id[vi.index(15, 16)], 1u);
  EXPECT_EQ(vi.id[vi.index(17, 16)], 2u);
}

model::Scene one_triangle(bool counter_clockwise, model::Cull cull) {
  model::Scene s = base_scene();
  s.objects.push_back(counter_clockwise
                          ? triangle_object({-2, -2, 0}, {2, -2, 0}, {-2, 2, 0})
                          : triangle_object({-2, -2, 0}, {-2, 2, 0}, {2, -2, 0}));
  s.objects.back().cull = cull;
  return s;
}

TEST(Coverage, CullingBackAndFront) {
  RenderLog log;
  render(one_triangle(true, model::Cull::back), options(53), &log);
  EXPECT_EQ(log.covered_pixels, 120u);
  EXPECT_EQ(log.culled_triangles, 0u);
  render(one_triangle(true, model::Cull::front), options(53), &log);
  EXPECT_EQ(log.covered_pixels, 0u);
  EXPECT_EQ(log.culled_triangles, 1u);
  render(one_triangle(false, model::Cull::back), options(53), &log);
  EXPECT_EQ(log.covered_pixels, 0u);
  EXPECT_EQ(log.culled_triangles, 1u);
  render(one_triangle(false, model::Cull::front), options(53), &log);
  EXPECT_EQ(log.covered_pixels, 120u);
}

// A triangle facing away from the eye, lit from the eye's side: one-sided lighting gives
// max(N·L, 0) = 0; two_sided flips N toward the viewer and gives Kd·Id = (0.5, 0.25, 0.75).
TEST(Coverage, TwoSidedFlipsTheNormalTowardTheViewer) {
  model::Scene s = one_triangle(false, model::Cull::none);
  const model::Image one = render(s, options(53));
  s.two_sided = true;
  const model::Image two = render(s, options(53));
  const std::size_t i = one.index(10, 20);
  ASSERT_EQ(one.id[i], 1u);
  EXPECT_EQ(one.r[i], 0.0f);
  EXPECT_EQ(one.b[i], 0.0f);
  EXPECT_EQ(two.r[i], 0.5f);
  EXPECT_EQ(two.g[i], 0.25f);
  EXPECT_EQ(two.b[i], 0.75f);
}

// Two coincident triangles with different materials: every pixel takes the lower id.
TEST(Coverage, EqualDepthGoesToTheLowerId) {
  model::Scene s = base_scene();
  model::Material red;
  red.diffuse = {1, 0, 0};
  s.materials.push_back(red);
  s.objects.push_back(triangle_object({-2, -2, 1}, {2, -1, 0.5}, {-1, 2, 0}));
  s.objects.push_back(s.objects.back());
  s.objects[1].material = 1;
  RenderLog log;
  const model::Image img = render(s, options(113), &log);
  ASSERT_GT(log.covered_pixels, 50u);
  for (std::size_t p = 0; p < img.pixel_count(); ++p) {
    if (img.id[p] == 0) continue;
    EXPECT_EQ(img.id[p], 1u);
    // Material 0 (Kd = (0.5, 0.25, 0.75)): r = 2g exactly and g > 0; the red one has g = 0.
    EXPECT_GT(img.g[p], 0.0f);
    EXPECT_EQ(img.r[p], 2.0f * img.g[p]);
  }
}

// A triangle from w = 4 to behind the eye, clipped at near = 0.5: its pixels are those whose
// ray meets the triangle at a depth ≥ near (raycast visibility of the same triangle), up to
// the snapping of the clipped vertices, and none lies behind the eye.
TEST(Coverage, NearPlaneClippingAgreesWithRaycast) {
  model::Scene s = base_scene();
  s.objects.push_back(triangle_object({-2, -2, 0}, {2, -1, 0}, {0, 1.5, 4.75}));
  RenderLog log;
  const model::Image raster = render(s, options(64), &log);
  EXPECT_EQ(log.clipped_triangles, 1u);
  EXPECT_EQ(log.dropped_triangles, 0u);
  const model::Image ray = render(s, options(64, VisibilityRequest::raycast));
  const auto expected = [&](int x, int y) {
    const std::size_t i = ray.index(x, y);
    return ray.id[i] != 0 && ray.depth[i] >= 0.5f;
  };
  int covered = 0, mismatches = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const std::size_t i = raster.index(x, y);
      const bool got = raster.id[i] != 0;
      covered += got ? 1 : 0;
      if (got) {
        EXPECT_GE(raster.depth[i], 0.5f);
        EXPECT_NEAR(raster.depth[i], ray.depth[i], 1e-3f * ray.depth[i]);
      }
      if (got == expected(x, y)) continue;
      ++mismatches;
      // A mismatch must sit on the boundary: some neighbour is expected the other way.
      bool boundary = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < 32 && ny < 32 && expected(nx, ny) != expected(x, y))
            boundary = true;
        }
      EXPECT_TRUE(boundary) << "interior mismatch at " << x << "," << y;
    }
  EXPECT_GT(covered, 100);
  EXPECT_LE(mismatches, 4);
}

TEST(Coverage, TriangleBehindTheNearPlaneIsDropped) {
  model::Scene s = base_scene();
  s.objects.push_back(triangle_object({-0.1, -0.1, 3.8}, {0.1, -0.1, 3.8}, {0, 0.1, 3.9}));
  s.objects.push_back(triangle_object({-2, -2, 5}, {2, -2, 5}, {0, 2, 6}));  // behind the eye
  RenderLog log;
  const model::Image img = render(s, options(64), &log);
  EXPECT_EQ(log.dropped_triangles, 2u);
  EXPECT_EQ(log.covered_pixels, 0u);
  for (std::uint32_t id : img.id) EXPECT_EQ(id, 0u);
}

}  // namespace
}  // namespace shadeproof::reference
