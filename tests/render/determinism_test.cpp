// Determinism across thread counts and runs, float32 inputs, MPFR, and --certify.
// (The fast path's: tests/fast/determinism_test.cpp.)
#include "scenes.hpp"

#include "../common/image_bits.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace shadeproof::reference {
namespace {

using testing::base_scene;
using testing::options;

// A sphere mesh (Gouraud, vertex normals by angle) in front of a tilted plane pair (Phong,
// Blinn), a point light with polynomial attenuation: 64×64, several tiles.
model::Scene busy_scene() {
  model::Scene s = base_scene(64);
  s.camera.eye = {0.3, 0.2, 3.5};
  s.camera.fov_y_deg = 50;
  s.global_ambient = {0.1, 0.1, 0.1};
  s.materials[0].ambient = {0.2, 0.1, 0.1};
  s.materials[0].specular = {0.3, 0.3, 0.3};
  s.materials[0].shininess = 20;
  s.lights[0].type = model::LightType::point;
  s.lights[0].position = {1.1, 2.3, 3.7};
  s.lights[0].attenuation = {model::AttenuationForm::polynomial, 1.0, 0.1, 0.01, false};
  model::Object ball;
  ball.name = "ball";
  ball.mesh = testing::test_sphere(0.9, 10, 20);
  ball.shading = model::Shading::gouraud;
  ball.normals = model::NormalSource::vertex;
  ball.vertex_weighting = model::VertexWeighting::angle;
  s.objects.push_back(ball);
  model::Object wall = testing::triangle_object({-3, -3, -1.3}, {3, -3, -0.7}, {-3, 3, -1.1});
  wall.shading = model::Shading::phong;
  s.objects.push_back(wall);
  return s;
}

bool identical(const model::Image& a, const model::Image& b) {
  return shadeproof::testing::first_bit_difference(a, b).empty();
}

TEST(Determinism, SamePixelsWithOneAndTwoThreads) {
  const model::Scene s = busy_scene();
  for (VisibilityRequest v : {VisibilityRequest::raster, VisibilityRequest::raycast}) {
    const model::Image one = render(s, options(64, v, 1));
    const model::Image two = render(s, options(64, v, 2));
    EXPECT_TRUE(identical(one, two));
    EXPECT_TRUE(identical(one, render(s, options(64, v, 2))));
  }
}

// Standard scenes at 40x40 (2x2 raster tiles of 32, ten raycast tasks of 4 rows): every
// channel bit-identical with 1, 2 and 8 threads and on a repeated run, in both visibilities
// (raster only where the scene can be rasterised), at the truth's precision.
class StandardSceneDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(StandardSceneDeterminism, EveryChannelIsIdenticalForAnyThreadCount) {
  model::Scene scene =
      model::load_scene(std::string(SHADEPROOF_SCENE_DIR) + "/" + GetParam() + ".json");
  scene.camera.width = scene.camera.height = 40;
  for (VisibilityRequest v : {VisibilityRequest::raster, VisibilityRequest::raycast}) {
    if (v == VisibilityRequest::raster && model::needs_raycast(scene)) continue;
    SCOPED_TRACE(v == VisibilityRequest::raster ? "raster" : "raycast");
    const model::Image one = render(scene, options(113, v, 1));
    for (const int threads : {2, 8, 8})
      EXPECT_EQ(shadeproof::testing::first_bit_difference(one, render(scene, options(113, v, threads))), "")
          << threads << " threads";
  }
}

// Meshes of every generator and an OBJ, eight lights, Cook-Torrance, an environment, and a
// traced scene (raycast only).
INSTANTIATE_TEST_SUITE_P(Scenes, StandardSceneDeterminism,
                         ::testing::Values("eight_lights", "obj_mesh", "cook_torrance_ggx",
                                           "environment_refract", "glass_over_checker"));

TEST(Determinism, MpfrIsReproducibleAndAgreesWithFloat128) {
  const model::Scene s = busy_scene();
  RenderLog log;
  const model::Image a = render(s, options(200, VisibilityRequest::raster, 2), &log);
  EXPECT_EQ(log.scalar, "mpfr");
  EXPECT_GE(log.precision_bits, 200);
  EXPECT_TRUE(identical(a, render(s, options(200, VisibilityRequest::raster, 1))));
  // float128 rounds to the same float32 values except near ties: at most a few pixels differ,
  // by one ulp.
  const model::Image q = render(s, options(113));
  int differ = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    ASSERT_EQ(a.id[i], q.id[i]);
    for (auto ch : {&model::Image::r, &model::Image::g, &model::Image::b}) {
      const float x = (a.*ch)[i], y = (q.*ch)[i];
      if (x != y) {
        ++differ;
        EXPECT_EQ(std::nextafter(x, y), y);
      }
    }
  }
  EXPECT_LE(differ, 3);
}

// Coefficients like 0.1 are not floats: rounding the inputs to float32 moves the colours by
// a few float32 ulps of the inputs (relative ~1e-7 each), never more than ~1e-5.
TEST(Determinism, Float32InputsDifferBySmallAmounts) {
  const model::Scene s = busy_scene();
  const model::Image exact = render(s, options(113));
  RenderOptions o = options(113);
  o.inputs_float32 = true;
  const model::Image rounded = render(s, o);
  int differ = 0;
  for (std::size_t i = 0; i < exact.pixel_count(); ++i) {
    if (exact.id[i] != rounded.id[i]) continue;  // a silhouette pixel may change hands
    const float d = std::abs(exact.r[i] - rounded.r[i]);
    differ += d > 0 ? 1 : 0;
    EXPECT_LE(d, 1e-5f * std::max(1.0f, std::abs(exact.r[i])));
  }
  EXPECT_GT(differ, 10);
}

TEST(Determinism, CertifyReportsAgreement) {
  model::Scene scene = busy_scene();
  scene.camera.width = 24;
  scene.camera.height = 24;
  RenderOptions o = options(113);
  o.certify = true;
  o.certify_samples = 1024;
  RenderLog log;
  render(scene, o, &log);  // 576 pixels ≤ certify_samples: all certified
  EXPECT_EQ(log.certified_pixels, 24u * 24u);
  EXPECT_EQ(log.certify_mismatches, 0u);
  EXPECT_EQ(log.certify_min_agreeing_bits, 24);
  // A larger image is sampled: every k-th pixel.
  scene.camera.width = 64;
  scene.camera.height = 64;
  o.certify_samples = 100;
  o.precision_bits = 64;
  render(scene, o, &log);
  EXPECT_EQ(log.certified_pixels, (64u * 64u + 40u) / 41u);  // k = ⌈4096/100⌉ = 41
  EXPECT_LE(log.certify_mismatches, 1u);
  EXPECT_GE(log.certify_min_agreeing_bits, 23);
}

// Float precision (24 bits) does not agree with its double-precision check everywhere: the
// certificate notices.
TEST(Determinism, CertifyDetectsLowPrecision) {
  model::Scene scene = busy_scene();
  scene.camera.width = 32;
  scene.camera.height = 32;
  RenderOptions o = options(24);
  o.certify = true;
  RenderLog log;
  render(scene, o, &log);
  EXPECT_EQ(log.certified_pixels, 32u * 32u);
  EXPECT_GT(log.certify_mismatches, 10u);
  EXPECT_LT(log.certify_min_agreeing_bits, 24);
}

TEST(Determinism, ProgressIsReportedFromTheCallingThread) {
  RenderOptions o = options(64);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> calls{0}, foreign{0};
  double last = -1;
  bool monotone = true;
  o.progress = [&](double f) {
    ++calls;
    if (std::this_thread::get_id() != caller) ++foreign;
    monotone &= f >= last && f <= 1.0;
    last = f;
  };
  render(busy_scene(), o);
  EXPECT_GE(calls.load(), 1);
  EXPECT_EQ(foreign.load(), 0);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.0);
}

}  // namespace
}  // namespace shadeproof::reference
