// Every compiled Highway target renders the same pixels: identical coverage, ids and depth,
// colours within a stated ulp bound of the best target's, in both modes.
#include "test_scenes.hpp"

#include <hwy/targets.h>

#include <cmath>
#include <cstring>
#include <random>

namespace shadeproof::fast::testing {
namespace {

using model::Vec3;

// Ordered-float distance: adjacent floats are 1 apart, ±0 equal.
std::int64_t ulp_distance(float a, float b) {
  auto key = [](float f) {
    std::int32_t i;
    std::memcpy(&i, &f, sizeof i);
    return i < 0 ? std::int64_t{INT32_MIN} - i : std::int64_t{i};
  };
  return std::llabs(key(a) - key(b));
}

// Floats below this magnitude are compared absolutely (a colour's noise floor, 2⁻²⁰).
constexpr float kFloor = 1.0f / (1 << 20);
std::int64_t colour_distance(float a, float b) {
  if (std::abs(a) < kFloor && std::abs(b) < kFloor) return 0;
  return ulp_distance(a, b);
}

// Many small lit triangles: three materials (Blinn, Phong, Cook–Torrance GGX exact), two
// attenuated point lights and a directional one, a local viewer, two-sided lighting and a
// sky reflection; Phong, Gouraud and flat objects, perspective and screen interpolation.
// 100 pixels wide: a row starts on a whole vector of 16 lanes only every fourth row and of 8
// every second, so the wider targets store some rows streamed and the others unaligned,
// while the 4-lane and scalar targets stream every row (StoreTile): both kinds of row are
// held to the same pixels.
model::Scene feature_scene() {
  model::Scene s = square_view_scene(100);
  s.camera.eye = {0.3, 0.2, 2.5};
  s.two_sided = true;
  s.viewer = model::Viewer::local;
  s.global_ambient = {0.05, 0.05, 0.05};
  s.environment.kind = model::EnvironmentKind::sky;
  model::Material blinn;
  blinn.diffuse = {0.6, 0.4, 0.2};
  blinn.specular = {0.4, 0.4, 0.4};
  blinn.shininess = 60;
  blinn.reflect = 0.2;
  model::Material phong = blinn;
  phong.specular_model = model::SpecularModel::phong;
  phong.shininess = 300;
  model::Material ct = blinn;
  ct.specular_model = model::SpecularModel::cook_torrance;
  ct.cook_torrance.distribution = model::Distribution::ggx;
  ct.cook_torrance.fresnel = model::FresnelForm::exact;
  ct.cook_torrance.roughness = 0.2;
  ct.refract = 0.3;
  s.materials = {blinn, phong, ct};
  model::Light a;
  a.position = {1, 1, 2};
  a.attenuation = {model::AttenuationForm::polynomial, 0.5, 0.2, 0.1, true};
  model::Light b;
  b.position = {-1, 0.5, 1};
  b.diffuse = {0.3, 0.5, 0.9};
  b.attenuation.form = model::AttenuationForm::inverse_square;
  model::Light c;
  c.type = model::LightType::directional;
  c.direction = Vec3(0.2, -1, -0.4).normalized();
  s.lights = {a, b, c};
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  const model::Shading shadings[] = {model::Shading::phong, model::Shading::gouraud,
                                     model::Shading::flat};
  for (int o = 0; o < 6; ++o) {
    std::vector<Vec3> p;
    std::vector<std::array<std::uint32_t, 3>> t;
    for (std::uint32_t k = 0; k < 20; ++k) {
      const Vec3 centre(u(rng), u(rng), 0.5 * u(rng));
      for (int j = 0; j < 3; ++j) p.push_back(centre + 0.35 * Vec3(u(rng), u(rng), u(rng)));
      t.push_back({3 * k, 3 * k + 1, 3 * k + 2});
    }
    auto obj = mesh_object(p, t, shadings[o % 3]);
    obj.material = o % 3;
    obj.normals = o < 3 ? model::NormalSource::vertex : model::NormalSource::face;
    obj.interpolation = o == 4 ? model::Interpolation::screen : model::Interpolation::perspective;
    s.objects.push_back(obj);
  }
  return s;
}

// The stated bounds against the best target. Accurate mode: the formulas are the same on
// every target, but SSE4, SSSE3 and the scalar fallback have no fused multiply-add, so each
// FMA there rounds twice (measured: 5 ulp). Fast mode: the reciprocal and reciprocal-sqrt
// estimates carry 14 bits on AVX3 and 12 on the others, so after one Newton step a unit
// vector differs by up to ~2⁻²² relative; 1 − R·V of a highlight with shininess n = 300
// amplifies that n times (measured: 85 ulp).
constexpr std::int64_t kAccurateUlpBound = 8;
constexpr std::int64_t kFastUlpBound = 256;

class TargetsAgree : public TargetTest {};

TEST_P(TargetsAgree, WithTheBestTarget) {
  const model::Scene s = feature_scene();
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    Options best;
    best.mode = mode;
    best.target = supported_targets().front();
    const model::Image want = render(s, best);
    const model::Image got = render(s, options(mode));
    std::int64_t worst = 0;
    std::size_t worst_pixel = 0, covered = 0;
    for (std::size_t i = 0; i < want.pixel_count(); ++i) {
      ASSERT_EQ(got.id[i], want.id[i]) << "pixel " << i % 96 << "," << i / 96;
      ASSERT_EQ(got.depth[i], want.depth[i]) << "pixel " << i % 96 << "," << i / 96;
      covered += want.id[i] != 0;
      for (auto ch : {&model::Image::r, &model::Image::g, &model::Image::b}) {
        const auto d = colour_distance((got.*ch)[i], (want.*ch)[i]);
        if (d > worst) {
          worst = d;
          worst_pixel = i;
        }
      }
    }
    EXPECT_LE(worst, mode == Mode::accurate ? kAccurateUlpBound : kFastUlpBound) << "mode " << int(mode) << ", worst at pixel "
                                      << worst_pixel % 96 << "," << worst_pixel / 96;
    EXPECT_GT(covered, 1000u);
    RecordProperty(std::string("max_ulp_") + (mode == Mode::accurate ? "accurate" : "fast"),
                   static_cast<int>(worst));
  }
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(TargetsAgree);

// Target::automatic follows Highway's dispatch, which hwy::SetSupportedTargetsForTest forces.
TEST(Dispatch, AutomaticFollowsForcedTarget) {
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(t);
    Log log;
    render(square_view_scene(8), Options{}, &log);
    EXPECT_EQ(log.target, hwy::TargetName(t));
  }
  hwy::SetSupportedTargetsForTest(0);
}

// The generic all-features kernel computes the same image as the specialised kernels.
TEST(Kernels, GenericKernelAgreesWithSpecialised) {
  const model::Scene s = feature_scene();
  Options generic;
  generic.generic_kernel = true;
  const model::Image a = render(s, Options{}), b = render(s, generic);
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    EXPECT_LE(colour_distance(a.r[i], b.r[i]), 4) << i;
  }
}

}  // namespace
}  // namespace shadeproof::fast::testing
