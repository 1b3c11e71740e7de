// Mesa renders standard scenes; its coverage and primitive ids are compared with the
// reference's raster visibility pixel by pixel, its colours and depth with the reference's.
// Mesa is started for real (both Gallium drivers).
#include "shadeproof/mesa/mesa_backend.hpp"
#include "shadeproof/model/scene_io.hpp"
#if SHADEPROOF_HAVE_REFERENCE
#include "shadeproof/render/reference_renderer.hpp"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shadeproof::mesa {
namespace {

model::Scene standard(const std::string& name) {
  return model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/" + name + ".json");
}

struct Case {
  const char* scene;
  Driver driver;
};

// Depth is 1/gl_FragCoord.w: llvmpipe's agrees with the reference's w = 1/Σ(b_i/w_i) to a few
// float32 roundings of the interpolation (measured ≤ 5.0e-6 relative, gouraud_sphere and
// phong_sphere), softpipe's less closely there (measured 1.6e-5 on
// gouraud_sphere): bounds 1e-5 and 4e-5.
double depth_bound(Driver driver) { return driver == Driver::llvmpipe ? 1e-5 : 4e-5; }

class MesaAgainstReference : public ::testing::TestWithParam<Case> {};

TEST_P(MesaAgainstReference, SameCoverageIdsAndNearbyColours) {
#if !SHADEPROOF_HAVE_REFERENCE
  GTEST_SKIP() << "this build has no reference backend";
#else
  const model::Scene scene = standard(GetParam().scene);
  Options options;
  options.driver = GetParam().driver;
  std::string why;
  ASSERT_TRUE(available(options.driver, &why)) << why;
  Log log;
  const model::Image gl = render(scene, options, &log);
  EXPECT_NE(log.renderer.find(to_string(options.driver)), std::string::npos) << log.renderer;
  EXPECT_EQ(gl.metadata.at("shadeproof:gl_driver"), to_string(options.driver));

  reference::RenderOptions ro;
  ro.precision_bits = 53;
  ro.visibility = reference::VisibilityRequest::raster;
  const model::Image ref = reference::render(scene, ro);
  ASSERT_EQ(gl.pixel_count(), ref.pixel_count());
  std::size_t coverage_differs = 0, covered = 0;
  double worst_colour = 0, worst_depth = 0;
  for (std::size_t k = 0; k < ref.pixel_count(); ++k) {
    if (gl.coverage[k] != ref.coverage[k] || gl.id[k] != ref.id[k]) {
      ++coverage_differs;
      continue;
    }
    if (ref.coverage[k] == 0) {  // the background, exactly
      EXPECT_EQ(gl.r[k], ref.r[k]);
      EXPECT_EQ(gl.depth[k], ref.depth[k]);
      continue;
    }
    ++covered;
    for (auto channel : {&model::Image::r, &model::Image::g, &model::Image::b}) {
      const double a = (gl.*channel)[k], b = (ref.*channel)[k];
      worst_colour = std::max(worst_colour, std::abs(a - b) / std::max(std::abs(b), 0x1p-10));
    }
    worst_depth = std::max(worst_depth,
                           std::abs(double(gl.depth[k]) - double(ref.depth[k])) /
                               double(ref.depth[k]));
  }
  EXPECT_GT(covered, 1000u);
  // llvmpipe's top-left rule on the reference's snapped vertices owns the same pixels.
  EXPECT_EQ(coverage_differs, 0u);
  // The sanity bound of a float32 renderer lighting the same scene (the standard gate holds
  // each driver to the float32-input floor; the measured worst is below 1e-3 relative).
  EXPECT_LT(worst_colour, 1e-3);
  EXPECT_LT(worst_depth, depth_bound(options.driver));
#endif
}

INSTANTIATE_TEST_SUITE_P(
    Standard, MesaAgainstReference,
    ::testing::Values(Case{"gouraud_sphere", Driver::llvmpipe},  // fixed function
                      Case{"flat_cube", Driver::llvmpipe},       // fixed function, flat
                      Case{"phong_sphere", Driver::llvmpipe},    // GLSL per pixel
                      Case{"attenuation_clamped", Driver::llvmpipe},  // GLSL per vertex
                      Case{"raster_pixel_centre_edges", Driver::llvmpipe},
                      Case{"gouraud_sphere", Driver::softpipe},
                      Case{"cook_torrance_ggx", Driver::softpipe}),
    [](const auto& param_info) {
      return std::string(param_info.param.scene) + "_" + to_string(param_info.param.driver);
    });

// softpipe resolves pixel centres exactly on an edge by another rule than the top-left rule of
// the reference and llvmpipe: on a scene whose edges all pass through pixel centres (a grid
// of 4×4 quads, docs/mesa.md "Coverage"), it gives such a pixel to the triangle on its left
// or above it, where the reference gives it to the one on its right or below; off the edges
// it owns exactly the reference's pixels.
TEST(MesaCoverage, SoftpipeGivesPixelCentresOnEdgesToTheTriangleLeftOrAbove) {
#if !SHADEPROOF_HAVE_REFERENCE
  GTEST_SKIP() << "this build has no reference backend";
#else
  const model::Scene scene = standard("raster_pixel_centre_edges");
  Options softpipe;
  softpipe.driver = Driver::softpipe;
  const model::Image soft = render(scene, softpipe);
  reference::RenderOptions ro;
  ro.precision_bits = 53;
  const model::Image ref = reference::render(scene, ro);
  const int w = ref.width, h = ref.height;
  std::size_t differ = 0, left_or_above = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = ref.index(x, y);
      if (soft.id[k] == ref.id[k]) continue;
      ++differ;
      const bool from_left = x > 0 && soft.id[k] == ref.id[ref.index(x - 1, y)];
      const bool from_above = y > 0 && soft.id[k] == ref.id[ref.index(x, y - 1)];
      left_or_above += from_left || from_above;
    }
  EXPECT_EQ(differ, 1136u);
  EXPECT_EQ(left_or_above, differ);
#endif
}

TEST(MesaRender, SameImageEveryTime) {
  const model::Scene scene = standard("phong_vs_blinn");
  const model::Image a = render(scene, {});
  Options two_threads;
  two_threads.threads = 2;
  const model::Image b = render(scene, two_threads);
  EXPECT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b && a.id == b.id && a.depth == b.depth);
}

}  // namespace
}  // namespace shadeproof::mesa
