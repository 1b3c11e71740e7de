// The facts about POV-Ray 3.7 the backend relies on (docs/povray.md), each verified by a tiny
// render of hand-written SDL compared with values computed here from the closed-form formula.
#include "povray_test_util.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>

namespace shadeproof::povray::test {
namespace {

using V3 = Eigen::Vector3d;

constexpr int kSize = 16;
constexpr double kFov = 60.0;

// Where the centre of pixel (i, j) of the camera_sdl(kFov) camera meets the plane z = 0,
// from docs/conventions.md's ray d = forward + sx·t·a·right + sy·t·up (right = x, up = y).
V3 plane_point(int i, int j, int w = kSize, int h = kSize) {
  const double t = std::tan(kFov * std::numbers::pi / 360.0);
  const double a = static_cast<double>(w) / h;
  return {5 * (2 * (i + 0.5) / w - 1) * t * a, 5 * (1 - 2 * (j + 0.5) / h) * t, 0};
}

const V3 kEye{0, 0, 5};
const V3 kLight{1, 2, 3};
const V3 kLightColour{0.9, 0.7, 0.5};
const V3 kPigment{0.8, 0.6, 0.4};

model::Image render_sdl(const std::string& body, const std::string& ambient_light = "<0,0,0>",
                        int max_trace = 5, int w = kSize, int h = kSize, double fov = kFov) {
  return run_sdl(header_sdl(ambient_light, max_trace) + camera_sdl(fov, w, h) + body, w, h,
                 OutputFormat::png16, Options{});
}

// The plane z = 0 (normal +z) with the pigment kPigment and `finish`, under one light.
std::string lit_plane(const std::string& finish, const std::string& light_extra = "",
                      const std::string& extra = "") {
  return "light_source { <1,2,3> color rgb <0.9,0.7,0.5> " + light_extra + " }\n" +
         "plane { <0,0,1>, 0 no_shadow texture { pigment { rgb <0.8,0.6,0.4> } finish { " +
         finish + " } } }\n" + extra;
}

// Largest |POV − expected| over pixels and channels; expected(P, channel).
double max_error(const model::Image& image, const std::function<double(const V3&, int)>& expected) {
  double worst = 0;
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const V3 p = plane_point(i, j, image.width, image.height);
      const std::size_t k = image.index(i, j);
      const double got[3] = {image.r[k], image.g[k], image.b[k]};
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - expected(p, c)));
    }
  return worst;
}

const V3 kN{0, 0, 1};
V3 to_light(const V3& p) { return (kLight - p).normalized(); }
V3 to_eye(const V3& p) { return (kEye - p).normalized(); }
double lambert(const V3& p) { return std::max(kN.dot(to_light(p)), 0.0); }

TEST(PovrayFacts, SixteenBitPngIsLinearRoundedToNearestStep) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl("background { rgb <0.25,0.5,0.75> }\n", "<0,0,0>", 5, 4, 4);
  // round(0.25·65535) = 16384, round(0.5·65535) = 32768, round(0.75·65535) = 49151.
  EXPECT_EQ(image.r[5], 16384.0f / 65535.0f);
  EXPECT_EQ(image.g[5], 32768.0f / 65535.0f);
  EXPECT_EQ(image.b[5], 49151.0f / 65535.0f);
}

// A plane facing the camera whose colour encodes the hit point (x/20 + ½ in red, y/20 + ½ in
// green): a ray through anything but our pixel centre moves the hit by ≥ 0.2, 50 steps.
TEST(PovrayFacts, CameraRaysMatchOurPixelCentres) {
  SHADEPROOF_REQUIRE_POVRAY();
  const int w = 16, h = 8;
  const auto image = render_sdl(
      "plane { <0,0,1>, 0 no_shadow texture { pigment { average pigment_map {\n"
      " [1 function { x*0.05+0.5 } color_map { [0 rgb 0] [1 rgb <2,0,0>] }]\n"
      " [1 function { y*0.05+0.5 } color_map { [0 rgb 0] [1 rgb <0,2,0>] }] } }\n"
      " finish { ambient rgb <1,1,1> emission rgb <0,0,0> diffuse 0 phong 0 specular 0 } } }\n",
      "<1,1,1>", 5, w, h);
  const double err = max_error(image, [](const V3& p, int c) {
    return c == 0 ? p.x() * 0.05 + 0.5 : c == 1 ? p.y() * 0.05 + 0.5 : 0.0;
  });
  EXPECT_LE(err, kTolerance);
}

TEST(PovrayFacts, AmbientIsPigmentTimesAmbientTimesAmbientLight) {
  SHADEPROOF_REQUIRE_POVRAY();
  const V3 ambient_light{0.5, 0.25, 1};
  const auto image = render_sdl(lit_plane("ambient rgb <0.7,0.3,0.5> emission 0 diffuse 0 phong 0 "
                                          "specular 0"),
                                "<0.5,0.25,1>");
  const V3 finish{0.7, 0.3, 0.5};
  EXPECT_LE(max_error(image, [&](const V3&, int c) {
              return kPigment[c] * finish[c] * ambient_light[c];
            }),
            kTolerance);
}

TEST(PovrayFacts, DiffuseIsLambertTimesPigmentTimesLight) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl(lit_plane("ambient 0 emission 0 diffuse 0.9 brilliance 1 phong 0 "
                                          "specular 0"));
  EXPECT_LE(max_error(image, [](const V3& p, int c) {
              return 0.9 * kPigment[c] * kLightColour[c] * lambert(p);
            }),
            kTolerance);
}

TEST(PovrayFacts, EmissionIsMultipliedByThePigment) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl(lit_plane("ambient 0 emission rgb <0.3,0.6,0.9> diffuse 0 "
                                          "phong 0 specular 0"));
  const V3 e{0.3, 0.6, 0.9};
  EXPECT_LE(max_error(image, [&](const V3&, int c) { return e[c] * kPigment[c]; }), kTolerance);
}

TEST(PovrayFacts, PhongIsReflectedViewDotLightToTheSizeTimesLightOnly) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl(lit_plane("ambient 0 emission 0 diffuse 0 phong 0.8 "
                                          "phong_size 7 specular 0"));
  EXPECT_LE(max_error(image, [](const V3& p, int c) {
              const V3 l = to_light(p);
              const V3 r = 2 * kN.dot(l) * kN - l;  // the lecture's R = 2(N·L)N − L
              return 0.8 * kLightColour[c] * std::pow(std::max(r.dot(to_eye(p)), 0.0), 7.0);
            }),
            kTolerance);
}

TEST(PovrayFacts, SpecularIsBlinnWithExponentOneOverRoughness) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl(lit_plane("ambient 0 emission 0 diffuse 0 phong 0 "
                                          "specular 0.6 roughness 0.2"));
  EXPECT_LE(max_error(image, [](const V3& p, int c) {
              const V3 hv = (to_light(p) + to_eye(p)).normalized();
              return 0.6 * kLightColour[c] * std::pow(std::max(kN.dot(hv), 0.0), 5.0);
            }),
            kTolerance);
}

// A light grazing from behind the plane: N·L < 0 everywhere while R·V > 0 at some pixels,
// so a highlight computed without the N·L test would show.
TEST(PovrayFacts, HighlightsAreZeroWhenTheLightIsBehindTheSurface) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl(
      "light_source { <-30,0,-0.5> color rgb <1,1,1> }\n"
      "plane { <0,0,1>, 0 no_shadow texture { pigment { rgb <1,1,1> } finish { ambient 0 "
      "emission 0 diffuse 0 phong 1 phong_size 1 specular 1 roughness 1 } } }\n");
  EXPECT_LE(max_error(image, [](const V3&, int) { return 0.0; }), kTolerance);
}

TEST(PovrayFacts, FadeIsTwoOverOnePlusDOverDToThePower) {
  SHADEPROOF_REQUIRE_POVRAY();
  for (const double power : {1.0, 2.0, 2.5}) {
    const double distance = 1.5;
    const auto image = render_sdl(
        lit_plane("ambient 0 emission 0 diffuse 0.9 brilliance 1 phong 0 specular 0",
                  "fade_distance 1.5 fade_power " + std::to_string(power)));
    EXPECT_LE(max_error(image, [&](const V3& p, int c) {
                const double d = (kLight - p).norm();
                return 0.9 * kPigment[c] * kLightColour[c] * lambert(p) * 2 /
                       (1 + std::pow(d / distance, power));
              }),
              kTolerance)
        << "fade_power " << power;
  }
}

TEST(PovrayFacts, ParallelLightUsesPointAtMinusLocation) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_sdl(lit_plane("ambient 0 emission 0 diffuse 0.9 brilliance 1 phong 0 "
                                          "specular 0",
                                          "parallel point_at <0,0,0>"));
  const double cos_l = kN.dot(kLight.normalized());
  EXPECT_LE(max_error(image, [&](const V3&, int c) {
              return 0.9 * kPigment[c] * kLightColour[c] * cos_l;
            }),
            kTolerance);
}

// An occluder outside the view between the light and the plane: no_shadow removes its shadow
// (and without no_shadow the shadow is there, so the test can fail).
TEST(PovrayFacts, NoShadowOnTheOccluderRemovesItsShadow) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto scene = [](const std::string& flag) {
    return "light_source { <6,0,1> color rgb <1,1,1> }\n"
           "plane { <0,0,1>, 0 no_shadow texture { pigment { rgb 1 } finish { ambient 0 "
           "emission 0 diffuse 1 brilliance 1 phong 0 specular 0 } } }\n"
           "sphere { <4,0,0.8>, 0.3 " + flag + " texture { pigment { rgb 1 } finish { ambient 0 "
           "emission 0 diffuse 0 phong 0 specular 0 } } }\n";
  };
  const auto unshadowed = [](const V3& p, int) {
    return std::max(kN.dot((V3(6, 0, 1) - p).normalized()), 0.0);
  };
  EXPECT_LE(max_error(render_sdl(scene("no_shadow")), unshadowed), kTolerance);
  EXPECT_GT(max_error(render_sdl(scene("")), unshadowed), 0.05);
}

}  // namespace
}  // namespace shadeproof::povray::test
