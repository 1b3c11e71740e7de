// Suite scenes rendered by POV-Ray and by the reference in raycast mode, pixel by pixel.
#include "povray_test_util.hpp"
#include "shadeproof/model/scene_io.hpp"

#if SHADEPROOF_HAVE_REFERENCE
#include "shadeproof/render/reference_renderer.hpp"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace shadeproof::povray::test {
namespace {

#if SHADEPROOF_HAVE_REFERENCE

struct Worst {
  double error = 0;
  int x = -1, y = -1, channel = -1;
  double pov = 0, ref = 0;
};

Worst compare(const model::Image& pov, const model::Image& ref, double relative) {
  Worst worst;
  for (int y = 0; y < pov.height; ++y)
    for (int x = 0; x < pov.width; ++x) {
      const std::size_t k = pov.index(x, y);
      const float* a[3] = {&pov.r[k], &pov.g[k], &pov.b[k]};
      const float* b[3] = {&ref.r[k], &ref.g[k], &ref.b[k]};
      for (int c = 0; c < 3; ++c) {
        const double p = *a[c], r = *b[c];
        // Excess over the allowed error at this value: half its own step (the 16-bit step of
        // the exposure 2^-k it was read at, 2^k/65535) plus `relative` of that exposure's full
        // scale 2^k for POV-Ray's float32 arithmetic.
        const double step = pov.step[static_cast<std::size_t>(c)][k];
        const double allowed = step * (0.5 + relative * 65535.0);
        const double e = std::abs(p - r) - allowed;
        if (e > worst.error || worst.x < 0) worst = {e, x, y, c, p, r};
      }
    }
  return worst;
}

void render_both(const std::string& file, int size, model::Image& pov, model::Image& ref) {
  model::Scene scene = model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/" + file);
  scene.camera.width = size;  // the suite's scenes are square; a small image keeps it quick
  scene.camera.height = size;
  for (const auto& t : classify(scene))
    ASSERT_NE(t.fidelity, Fidelity::not_expressible) << file << ": " << t.term << ": " << t.why;
  Log log;
  pov = render(scene, Options{}, &log);
  reference::RenderOptions options;
  options.precision_bits = 53;
  options.visibility = reference::VisibilityRequest::raycast;
  options.threads = 2;
  ref = reference::render(scene, options);
}

// The threshold: POV-Ray's 16-bit output at exposure 2^-k is within half a step (2^k·7.63e-6)
// of its own value; its colours are float32 and its mesh vertices and normals are stored as
// float (relative rounding 6e-8, a few operations: ~1e-6 of the exposure's full scale 2^k),
// so |POV − reference| ≤ 2^k·(7.63e-6 + 1e-6).
constexpr double kRelative = 1e-6;

class EndToEnd : public ::testing::TestWithParam<const char*> {};

TEST_P(EndToEnd, PovrayMatchesTheReferenceRaycast) {
  SHADEPROOF_REQUIRE_POVRAY();
  model::Image pov, ref;
  render_both(GetParam(), 24, pov, ref);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(pov.has_step()) << GetParam();
  const Worst w = compare(pov, ref, kRelative);
  // Not a vacuous match: the scene is lit somewhere.
  EXPECT_GT(*std::max_element(ref.r.begin(), ref.r.end()), 0.1f) << GetParam();
  std::printf("%s: worst excess over the allowance %.3g at (%d, %d) channel %d: POV-Ray %.9g, "
              "reference %.9g\n", GetParam(), w.error, w.x, w.y, w.channel, w.pov, w.ref);
  // Coverage from POV-Ray's alpha equals the reference's ray cast at every pixel centre.
  EXPECT_EQ(pov.metadata.at("shadeproof:coverage"), "alpha") << GetParam();
  int coverage_differs = 0, covered = 0;
  for (std::size_t k = 0; k < pov.pixel_count(); ++k) {
    coverage_differs += pov.coverage[k] != ref.coverage[k];
    covered += ref.coverage[k] != 0.0f;
  }
  EXPECT_EQ(coverage_differs, 0) << GetParam();
  EXPECT_GT(covered, 0) << GetParam();
  EXPECT_LT(covered, static_cast<int>(pov.pixel_count())) << GetParam() << ": no background";
  EXPECT_LE(w.error, 0.0) << GetParam() << ": worst pixel (" << w.x << ", " << w.y
                                << ") channel " << w.channel << ": POV-Ray " << w.pov
                                << ", reference " << w.ref;
}

INSTANTIATE_TEST_SUITE_P(Suite, EndToEnd,
                         ::testing::Values("analytic_sphere.json", "phong_sphere.json",
                                           "phong_vs_blinn.json", "near_plane.json"));

#else

TEST(EndToEnd, PovrayMatchesTheReferenceRaycast) {
  GTEST_SKIP() << "reference renderer unavailable in this build";
}

#endif

}  // namespace
}  // namespace shadeproof::povray::test
