// POV-Ray 3.7 facts about meshes and traced rays (docs/povray.md), each verified by a tiny
// render of hand-written SDL against values computed here in closed form.
#include "povray_test_util.hpp"
#include "trace_util.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <limits>
#include <optional>

namespace shadeproof::povray::test {
namespace {

// One large triangle in z = 0 with given corner normals, white, diffuse 1, light at (1,2,3).
const std::array<V3, 3> kCorners = {V3(-10, -10, 0), V3(10, -10, 0), V3(0, 10, 0)};

model::Image render_triangle(const std::array<V3, 3>& normals) {
  const std::string sdl =
      header_sdl() + camera_sdl(60, 16, 16) + "light_source { <1,2,3> color rgb <1,1,1> }\n" +
      "mesh2 { vertex_vectors { 3, " + vec(kCorners[0]) + ", " + vec(kCorners[1]) + ", " +
      vec(kCorners[2]) + " }\n normal_vectors { 3, " + vec(normals[0]) + ", " + vec(normals[1]) +
      ", " + vec(normals[2]) + " }\n face_indices { 1, <0,1,2> } normal_indices { 1, <0,1,2> }\n" +
      " no_shadow texture { pigment { rgb 1 } finish { ambient 0 emission 0 diffuse 1 "
      "brilliance 1 phong 0 specular 0 } } }\n";
  return run_sdl(sdl, 16, 16, OutputFormat::png16, Options{});
}

// max |POV − max(n(P)·L, 0)| over the image, n(P) from `normal_at`.
template <class F>
double triangle_error(const model::Image& image, F normal_at) {
  double worst = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const V3 d = ray(i, j, 16, 16, 60);
      const V3 p = V3(0, 0, 5) + 5 * d;  // z = 0 at parameter 5 (d.z = −1)
      const double expected = std::max(normal_at(p).dot((V3(1, 2, 3) - p).normalized()), 0.0);
      worst = std::max(worst, std::abs(static_cast<double>(image.r[image.index(i, j)]) - expected));
    }
  return worst;
}

// Barycentric weights of p in the triangle (exact for points of its plane z = 0).
std::array<double, 3> barycentrics(const V3& p) {
  auto area = [](const V3& a, const V3& b, const V3& c) { return (b - a).cross(c - a).z(); };
  const double total = area(kCorners[0], kCorners[1], kCorners[2]);
  const double b0 = area(p, kCorners[1], kCorners[2]) / total;
  const double b1 = area(kCorners[0], p, kCorners[2]) / total;
  return {b0, b1, 1 - b0 - b1};
}

const std::array<V3, 3> kNormals = {V3(0.3, 0, 1).normalized(), V3(-0.2, 0.1, 1).normalized(),
                                    V3(0, -0.3, 1).normalized()};

TEST(PovrayTraceFacts, Mesh2NormalsAreInterpolatedByBarycentricsAndRenormalised) {
  SHADEPROOF_REQUIRE_POVRAY();
  // The first normal given at 3× length: POV-Ray normalises each one before interpolating.
  const auto image = render_triangle({3 * kNormals[0], kNormals[1], kNormals[2]});
  EXPECT_LE(triangle_error(image, [](const V3& p) {
              const auto b = barycentrics(p);
              return V3(b[0] * kNormals[0] + b[1] * kNormals[1] + b[2] * kNormals[2]).normalized();
            }),
            kTolerance);
}

TEST(PovrayTraceFacts, Mesh2NormalsAreTurnedTowardTheRay) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_triangle({-kNormals[0], -kNormals[1], -kNormals[2]});
  EXPECT_LE(triangle_error(image, [](const V3& p) {
              const auto b = barycentrics(p);
              return V3(b[0] * kNormals[0] + b[1] * kNormals[1] + b[2] * kNormals[2]).normalized();
            }),
            kTolerance);
}

TEST(PovrayTraceFacts, Mesh2TriangleWithEqualNormalsIsFlat) {
  SHADEPROOF_REQUIRE_POVRAY();
  const auto image = render_triangle({kNormals[0], kNormals[0], kNormals[0]});
  EXPECT_LE(triangle_error(image, [](const V3&) { return V3(0, 0, 1); }), kTolerance);
  EXPECT_GT(triangle_error(image, [](const V3&) { return kNormals[0]; }), 0.05);
}

// Two facing mirrors, each emitting a different amount: the pixel sums one emission per hit,
// so it counts the hits max_trace_level allows; the ray past the limit is black (not the grey
// background).
TEST(PovrayTraceFacts, MaxTraceLevelCountsHitsAndIsBlackAtTheLimit) {
  SHADEPROOF_REQUIRE_POVRAY();
  const double front = 0.1, back = 0.01;
  for (const int level : {1, 2, 3, 5}) {
    const std::string sdl =
        header_sdl("<0,0,0>", level) + camera_sdl(30, 4, 4) +
        "background { rgb <0.5,0.5,0.5> }\n"
        "plane { <0,0,1>, 0 no_shadow texture { pigment { rgb 1 } finish { ambient 0 "
        "emission 0.1 diffuse 0 phong 0 specular 0 reflection rgb <1,1,1> } } }\n"
        "plane { <0,0,1>, 10 no_shadow texture { pigment { rgb 1 } finish { ambient 0 "
        "emission 0.01 diffuse 0 phong 0 specular 0 reflection rgb <1,1,1> } } }\n";
    const auto image = run_sdl(sdl, 4, 4, OutputFormat::png16, Options{});
    double expected = 0;
    for (int hit = 0; hit < level; ++hit) expected += hit % 2 == 0 ? front : back;
    EXPECT_NEAR(image.r[image.index(1, 1)], expected, kTolerance) << "max_trace_level " << level;
  }
}

// Snell's law with T = −V/η − (cos θt − cos θi/η)·N at both faces of a glass wedge, total
// internal reflection falling back to reflection (with full weight), checked through the
// direction of the ray that finally leaves: the sky shows its direction d as ½ + d/2 in RGB.
TEST(PovrayTraceFacts, RefractionFollowsSnellAndTotalInternalReflectionReflects) {
  SHADEPROOF_REQUIRE_POVRAY();
  const double eta = 1.5, alpha = 35 * std::numbers::pi / 180;
  const V3 bottom(std::sin(alpha), 0, -std::cos(alpha));  // outward, through (0,0,−1)
  const double offset = bottom.dot(V3(0, 0, -1));
  const int w = 16, h = 1;
  const double fov = 20.0;  // vertical: ±70° horizontally at aspect 16, enough for TIR
  const std::string sdl =
      header_sdl("<1,1,1>", 10) + camera_sdl(fov, w, h) +
      wedge_under_direction_sky_sdl(bottom, offset, 1);
  const auto image = run_sdl(sdl, w, h, OutputFormat::png16, Options{});
  int tir_pixels = 0;
  for (int i = 0; i < w; ++i) {
    V3 d = ray(i, 0, w, h, fov).normalized();
    V3 p = V3(0, 0, 5) + (5 / -d.z()) * d;
    // Rays beyond the wedge's apex line (x > cot α at z = 0) miss it and go straight.
    if (bottom.dot(p) <= offset) {
      d = *refract(d, V3(0, 0, 1), eta);
      for (int bounce = 0; bounce < 8; ++bounce) {
        // The next face from inside: the top z = 0 (outward +z) or the bottom face.
        const double s_top = d.z() > 0 ? -p.z() / d.z() : std::numeric_limits<double>::infinity();
        const double den = bottom.dot(d);
        const double s_bottom = den > 0 ? (offset - bottom.dot(p)) / den : std::numeric_limits<double>::infinity();
        if (std::isinf(s_top) && std::isinf(s_bottom)) break;  // out the wedge's open end
        const V3 n = s_top < s_bottom ? V3(0, 0, 1) : bottom;
        p += std::min(s_top, s_bottom) * d;
        if (auto t = refract(d, -n, 1 / eta)) {
          d = *t;
          break;
        }
        d -= 2 * d.dot(n) * n;  // total internal reflection
        ++tir_pixels;
      }
    }
    const std::size_t k = image.index(i, 0);
    EXPECT_NEAR(image.r[k], 0.5 + 0.5 * d.x(), kTolerance) << "pixel " << i;
    EXPECT_NEAR(image.g[k], 0.5 + 0.5 * d.y(), kTolerance) << "pixel " << i;
    EXPECT_NEAR(image.b[k], 0.5 + 0.5 * d.z(), kTolerance) << "pixel " << i;
  }
  EXPECT_GT(tir_pixels, 3);  // the scene does exercise total internal reflection
}

// A transmitting pigment (rgbt t) scales ambient, diffuse and emission by (1 − t) and adds
// t·(what lies behind), unfiltered; the highlight is not scaled.
TEST(PovrayTraceFacts, TransmitScalesLocalTermsButNotHighlights) {
  SHADEPROOF_REQUIRE_POVRAY();
  const double t = 0.25;
  const std::string sdl =
      header_sdl("<1,1,1>") + camera_sdl(60, 8, 8) + "light_source { <0,0,100> color rgb 1 }\n"
      "plane { <0,0,1>, 0 no_shadow texture { pigment { rgbt <0.5,0.5,0.5,0.25> } finish { "
      "ambient 0.2 emission 0.1 diffuse 0.3 brilliance 1 phong 0 specular 0.3 roughness 1 "
      "reflection 0 } } interior { ior 1 } }\n"
      "plane { <0,0,1>, -1 no_shadow texture { pigment { rgb <0,0,1> } finish { ambient 1 "
      "emission 0 diffuse 0 phong 0 specular 0 } } }\n";
  const auto image = run_sdl(sdl, 8, 8, OutputFormat::png16, Options{});
  const V3 light(0, 0, 100);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const V3 p = V3(0, 0, 5) + 5 * ray(i, j, 8, 8, 60);
      const V3 l = (light - p).normalized();
      const V3 hv = (l + (V3(0, 0, 5) - p).normalized()).normalized();
      const double local = 0.5 * (0.2 + 0.1 + 0.3 * l.z());
      const double highlight = 0.3 * hv.z();
      const std::size_t k = image.index(i, j);
      EXPECT_NEAR(image.r[k], (1 - t) * local + highlight, kTolerance);
      EXPECT_NEAR(image.b[k], (1 - t) * local + highlight + t * 1.0, kTolerance);
    }
}

}  // namespace
}  // namespace shadeproof::povray::test
