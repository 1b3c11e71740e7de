// POV-Ray's checker pigment (docs/povray.md), verified by tiny renders of hand-written SDL
// against the closed-form rule computed here.
//
// The rule: at the pattern point q = M⁻¹·P (M the pigment's transform), value = parity of
//   floor(q.x + ε) + floor(q.y + ε) + floor(q.z + ε),   ε = 10⁻¹⁰,
// colour 1 where even, colour 2 where odd. Older POV-Ray sources add Small_Tolerance = 0.001
// instead; 3.7.0.10 was measured here: q.z = −5·10⁻⁸ … −2·10⁻¹⁰ stays in cell −1,
// −0.9·10⁻¹⁰ is in cell 0 (ε is POV-Ray's EPSILON). The tests place every pixel's q inside
// a cell in x and y (half-integers, both signs) and move q.z across the ε band: the naive
// floor(q) and the rule disagree on the whole image.
#include "povray_test_util.hpp"

#include <Eigen/Core>

namespace shadeproof::povray::test {
namespace {

using V3 = Eigen::Vector3d;

constexpr int kSize = 16;
constexpr double kFov = 60.0;

// Pixel centre (i, j) of camera_sdl(kFov) on the plane z = 0 (docs/conventions.md's ray).
V3 plane_point(int i, int j) {
  const double t = std::tan(kFov * std::numbers::pi / 360.0);
  return {5 * (2 * (i + 0.5) / kSize - 1) * t, 5 * (1 - 2 * (j + 0.5) / kSize) * t, 0};
}

// The cell width that puts neighbouring pixel centres one cell apart: q.x = i − 7.5.
double cell() { return 5 * 2 * std::tan(kFov * std::numbers::pi / 360.0) / kSize; }

int parity(double sum) { return static_cast<int>(std::abs(std::fmod(sum, 2.0))); }
constexpr double kEpsilon = 1e-10;
int pov_rule(const V3& q) {
  return parity(std::floor(q.x() + kEpsilon) + std::floor(q.y() + kEpsilon) +
                std::floor(q.z() + kEpsilon));
}
int naive_rule(const V3& q) {
  return parity(std::floor(q.x()) + std::floor(q.y()) + std::floor(q.z()));
}

const V3 kColour1{0.25, 0.5, 0.75};
const V3 kColour2{0.75, 0.5, 0.125};

// The plane z = 0 with `checker rgb kColour1, rgb kColour2 scale s translate <0,0,−q_z·s>`
// seen with ambient 1 only, so each pixel is its cell's colour: q = (P − t)/s, q.z = q_z.
model::Image render_checker(double q_z) {
  const double s = cell();
  char pigment[300];
  std::snprintf(pigment, sizeof pigment,
                "pigment { checker rgb <0.25,0.5,0.75>, rgb <0.75,0.5,0.125> scale %.17g "
                "translate <0,0,%.17g> }",
                s, -q_z * s);
  const std::string body = std::string("plane { <0,0,1>, 0 no_shadow texture { ") + pigment +
                           " finish { ambient rgb <1,1,1> emission 0 diffuse 0 phong 0 "
                           "specular 0 } } }\n";
  return run_sdl(header_sdl("<1,1,1>") + camera_sdl(kFov, kSize, kSize) + body, kSize, kSize,
                 OutputFormat::png16, Options{});
}

struct Agreement {
  double worst = 0;        // largest |POV − expected| under POV-Ray's rule
  int naive_disagree = 0;  // pixels where the naive floor(q) picks the other colour
};

Agreement check(const model::Image& image, double q_z) {
  Agreement out;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const V3 p = plane_point(i, j);
      const V3 q{p.x() / cell(), p.y() / cell(), q_z};
      const V3& want = pov_rule(q) == 0 ? kColour1 : kColour2;
      const std::size_t k = image.index(i, j);
      const double got[3] = {image.r[k], image.g[k], image.b[k]};
      for (int c = 0; c < 3; ++c) out.worst = std::max(out.worst, std::abs(got[c] - want[c]));
      out.naive_disagree += naive_rule(q) != pov_rule(q);
    }
  return out;
}

TEST(PovrayTextureFacts, CheckerIsParityOfFloorsShiftedByEpsilon) {
  SHADEPROOF_REQUIRE_POVRAY();
  // q.x = i − 7.5 and q.y = 7.5 − j: cell interiors on both sides of 0 (negative coordinates
  // take floor, not truncation: −0.5 is in cell −1).
  ASSERT_NEAR(plane_point(0, 0).x() / cell(), -7.5, 1e-12);
  // q.z = −0.5ε lies within the band: cell 0 for POV-Ray, −1 for floor(q).
  const Agreement inside = check(render_checker(-0.5 * kEpsilon), -0.5 * kEpsilon);
  EXPECT_LE(inside.worst, kTolerance);
  EXPECT_EQ(inside.naive_disagree, kSize * kSize);
  // q.z = −2ε is beyond it: cell −1 for both.
  const Agreement beyond = check(render_checker(-2 * kEpsilon), -2 * kEpsilon);
  EXPECT_LE(beyond.worst, kTolerance);
  EXPECT_EQ(beyond.naive_disagree, 0);
  // q.z = 1 − 0.5ε: the next cell already (1), floor(q) says 0.
  const Agreement below_one = check(render_checker(1 - 0.5 * kEpsilon), 1 - 0.5 * kEpsilon);
  EXPECT_LE(below_one.worst, kTolerance);
  EXPECT_EQ(below_one.naive_disagree, kSize * kSize);
}

// The checker selects the pigment, so it multiplies what the pigment multiplies — ambient,
// diffuse and emission — and not the highlights (phong is the light's colour only).
TEST(PovrayTextureFacts, CheckerColourMultipliesAmbientDiffuseEmissionNotHighlights) {
  SHADEPROOF_REQUIRE_POVRAY();
  const double s = cell();
  char body[900];
  std::snprintf(body, sizeof body,
                "light_source { <1,2,3> color rgb <0.9,0.7,0.5> }\n"
                "plane { <0,0,1>, 0 no_shadow texture { pigment { checker rgb <0.25,0.5,0.75>, "
                "rgb <0.75,0.5,0.125> scale %.17g translate <0,0,%.17g> } finish { ambient rgb "
                "<0.2,0.1,0.3> emission rgb <0.1,0.2,0.05> diffuse 0.5 brilliance 1 phong 0.3 "
                "phong_size 5 specular 0 } } }\n",
                s, 0.25 * s);
  const auto image = run_sdl(header_sdl("<0.5,1,0.5>") + camera_sdl(kFov, kSize, kSize) + body,
                             kSize, kSize, OutputFormat::png16, Options{});
  const V3 eye{0, 0, 5}, light{1, 2, 3}, light_colour{0.9, 0.7, 0.5}, n{0, 0, 1};
  const V3 ambient{0.2, 0.1, 0.3}, ambient_light{0.5, 1, 0.5}, emission{0.1, 0.2, 0.05};
  double worst = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const V3 p = plane_point(i, j);
      const V3& pigment = pov_rule({p.x() / s, p.y() / s, -0.25}) == 0 ? kColour1 : kColour2;
      const V3 l = (light - p).normalized(), v = (eye - p).normalized();
      const V3 r = 2 * n.dot(l) * n - l;
      const double lambert = std::max(n.dot(l), 0.0);
      const double highlight = std::pow(std::max(r.dot(v), 0.0), 5.0);
      const std::size_t k = image.index(i, j);
      const double got[3] = {image.r[k], image.g[k], image.b[k]};
      for (int c = 0; c < 3; ++c) {
        const double want = pigment[c] * (ambient[c] * ambient_light[c] + emission[c] +
                                          0.5 * lambert * light_colour[c]) +
                            0.3 * highlight * light_colour[c];
        worst = std::max(worst, std::abs(got[c] - want));
      }
    }
  EXPECT_LE(worst, kTolerance);
}

}  // namespace
}  // namespace shadeproof::povray::test
