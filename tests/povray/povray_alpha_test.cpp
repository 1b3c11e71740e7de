// POV-Ray's alpha channel as coverage (docs/povray.md): with `background { rgbt <…, 1> }` and
// +UA, alpha is exactly 0 where the camera ray misses and exactly 1 on opaque hits; behind a
// transmitting surface it is 1 only when secondary rays cannot reach the background.
#include "povray_test_util.hpp"

#include <Eigen/Core>

namespace shadeproof::povray::test {
namespace {

using V3 = Eigen::Vector3d;

constexpr int kSize = 16;
constexpr double kFov = 60.0;

// Whether the centre ray of pixel (i, j) (eye (0,0,5), docs/conventions.md) meets the sphere
// |P − c| = r; `margin` > 0 when the ray passes farther than that from the silhouette.
bool hits_sphere(int i, int j, const V3& c, double r, double* margin) {
  const double t = std::tan(kFov * std::numbers::pi / 360.0);
  const V3 d = V3((2 * (i + 0.5) / kSize - 1) * t, (1 - 2 * (j + 0.5) / kSize) * t, -1).normalized();
  const V3 oc = V3(0, 0, 5) - c;
  const double distance = (oc - oc.dot(d) * d).norm();  // of the ray's line from the centre
  *margin = std::abs(distance - r);
  return distance < r && oc.dot(d) < 0;
}

std::string sphere_sdl(const std::string& centre, const std::string& radius,
                       const std::string& pigment) {
  return "sphere { " + centre + ", " + radius + " no_shadow texture { pigment { " + pigment +
         " } finish { ambient 0 diffuse 0 emission 1 } } interior { ior 1.5 } }\n";
}

const std::string kBackground = "background { rgbt <0.25, 0.5, 0.75, 1> }\n";

model::Image render_body(const std::string& body) {
  return run_sdl(header_sdl() + camera_sdl(kFov, kSize, kSize) + kBackground + body, kSize,
                 kSize, OutputFormat::png16, Options{});
}

// Coverage of the image equals the sphere's at every pixel centre; *covered counts the hits.
void expect_sphere_coverage(const model::Image& image, const V3& c, double r, int* covered) {
  *covered = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      double margin = 0;
      const bool hit = hits_sphere(i, j, c, r, &margin);
      ASSERT_GT(margin, 1e-3) << "pixel (" << i << ", " << j << ") is too close to the edge";
      EXPECT_EQ(image.coverage[image.index(i, j)], hit ? 1.0f : 0.0f) << i << ", " << j;
      *covered += hit;
    }
}

TEST(PovrayFacts, AlphaIsZeroOnTheBackgroundAndOneOnOpaqueObjects) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_body(sphere_sdl("<0,0,0>", "1", "rgb <0.8,0.6,0.4>"));
  // "alpha": every alpha value was exactly 0 or 1 (no pixel had a value in between).
  EXPECT_EQ(image.metadata.at("shadeproof:coverage"), "alpha");
  int covered = 0;
  ASSERT_NO_FATAL_FAILURE(expect_sphere_coverage(image, V3(0, 0, 0), 1, &covered));
  EXPECT_GT(covered, 10);
  EXPECT_LT(covered, kSize * kSize - 10);
  // Straight alpha: covered pixels keep their colour (emission 0.8 → 52428), background 0.
  for (std::size_t k = 0; k < image.pixel_count(); ++k) {
    if (image.coverage[k] != 0.0f) {
      EXPECT_EQ(image.r[k], 52428.0f / 65535.0f) << k;
    } else {
      EXPECT_EQ(image.r[k], 0.0f) << k;
      EXPECT_EQ(image.b[k], 0.0f) << k;
    }
  }
}

// A transmitting sphere (t = 0.5) seen against the transparent background: its alpha is
// 1 − 0.5·0.5 = 0.75 (two surfaces), no coverage — the run reports coverage "unknown".
TEST(PovrayFacts, AlphaBehindGlassSeeingTheBackgroundIsPartial) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_body(sphere_sdl("<0,0,0>", "1", "rgbt <0.8,0.6,0.4,0.5>"));
  EXPECT_EQ(image.metadata.at("shadeproof:coverage"), "unknown");
  EXPECT_GT(std::stoi(image.metadata.at("shadeproof:povray_partial_alpha")), 10);
}

// POV-Ray's transmitted rays do not see no_image objects: the exporter's enclosing
// environment sphere does not catch a ray leaving the glass, which reaches the transparent
// background; alpha stays 0.75 as without the sphere, and the premultiplied colour is the
// glass over black, 0.5·0.8 + 0.5·(0.5·0.8) = 0.6. A visible sphere instead gives alpha 1
// and the same colour (its pigment is black).
TEST(PovrayFacts, NoImageObjectsAreInvisibleThroughTransmittingSurfaces) {
  SHADEPROOF_REQUIRE_POVRAY();
  const std::string glass = sphere_sdl("<0,0,0>", "1", "rgbt <0.8,0.6,0.4,0.5>");
  auto enclosing = [](const std::string& visibility) {
    return "sphere { <0,0,0>, 100 hollow " + visibility + " no_shadow texture { pigment { rgb "
           "0 } finish { ambient 0 diffuse 0 emission 1 } } }\n";
  };
  const auto hidden = render_body(glass + enclosing("no_image"));
  EXPECT_EQ(hidden.metadata.at("shadeproof:coverage"), "unknown");
  const std::size_t centre = hidden.index(kSize / 2, kSize / 2);
  EXPECT_NEAR(hidden.r[centre], 0.6, kTolerance);
  const auto visible = render_body(glass + enclosing(""));
  EXPECT_EQ(visible.coverage[centre], 1.0f);
  EXPECT_NEAR(visible.r[centre], 0.6, kTolerance);
}

}  // namespace
}  // namespace shadeproof::povray::test
