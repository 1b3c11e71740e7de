// The shading kernel (fast/src/shade-inl.h) gives a point the same bits whatever shares its
// vector: the accurate kernel forms S − P in double, and rescales it (by a power of two, lane
// by lane) only in vectors where some lane's |S − P| lies outside [2⁻⁴⁰, 2⁴⁰], leaving the
// lanes in range as they are (ToPointLight, fast/src/kernels-inl.h). Each point of a batch —
// runs of one anchor, an anchor returning after another, anchors one coordinate apart,
// vectors split between two anchors, ±0 and NaN anchors, points at a light, next to one and
// 2⁴¹ from every light — is compared with the same point shaded alone in a vector whose
// other lanes hold another anchor (one-lane targets: alone in its own call), with 13 lights
// (a group of 8, of 4 and one alone) and 17, on every target and in both modes. And the
// rescaling is exact: scaling a scene without ambient terms, lit by inverse-square point
// lights, by 2^k (k = ±30 in range; −50, ±45 and 55 outside it) scales every colour by
// exactly 4^−k.
#include "backend.hpp"
#include "frame.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <array>
#include <string>
#include <random>
#include <vector>

namespace shadeproof::fast::testing {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A Blinn triangle lit by `lights` lights: attenuated point lights (some near the points,
// where S − P's low part matters), unattenuated ones and directional ones.
model::Scene lit_scene(int lights) {
  model::Scene s = square_view_scene(16);
  s.viewer = model::Viewer::local;
  s.objects.push_back(mesh_object({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  model::Material m;
  m.specular_model = model::SpecularModel::blinn;
  m.shininess = 25;
  m.diffuse = {0.5, 0.6, 0.3};
  m.specular = {0.3, 0.3, 0.5};
  s.materials.push_back(m);
  for (int i = 0; i < lights; ++i) {
    model::Light l;
    const double a = 0.7 * i;
    if (i % 5 == 3) {
      l.type = model::LightType::directional;
      l.direction = model::Vec3(std::cos(a), std::sin(a), -1).normalized();
    } else {
      const double r = i % 3 == 0 ? 1e-3 : 2.0;
      l.position = {r * std::cos(a), r * std::sin(a), i % 3 == 0 ? 1e-3 : 1.5};
      if (i % 2 == 0) l.attenuation = {model::AttenuationForm::polynomial, 1, 0.05, 0.02, false};
    }
    l.diffuse = {0.3, 0.3, 0.3};
    l.specular = {0.2, 0.3, 0.4};
    s.lights.push_back(l);
  }
  return s;
}

struct Points {
  std::vector<float> c[9];  // anchor, normal, offset
  std::size_t size() const { return c[0].size(); }
  using F3 = std::array<float, 3>;
  void add(const F3& anchor, const F3& normal, const F3& offset) {
    for (int k = 0; k < 3; ++k) {
      c[k].push_back(anchor[k]);
      c[3 + k].push_back(normal[k]);
      c[6 + k].push_back(offset[k]);
    }
  }
};

// Runs of whole vectors of one anchor, an anchor that returns after another, anchors that
// differ from the one before in one coordinate only, vectors that two anchors share, anchors
// of ±0 and NaN components; offsets and normals vary by point. Then, lane by lane among
// points in range, points at the draw's first point light S (anchor fl(S), offset S − fl(S):
// |S − P| ≤ 2⁻⁴⁷), next to it (offset 0: |S − P| ≈ 2⁻²⁴|S|, in range) and 2⁴¹ away.
Points batch(std::size_t lanes, const detail::DrawParams& params) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Points::F3 anchors[] = {{0.25f, -0.5f, -1.0f}, {0.3f, 0.1f, -1.2f}, {0.0f, 0.2f, -0.9f},
                                {-0.0f, 0.2f, -0.9f},   {0.1f, nan, -1.0f},  {1e-3f, 1e-3f, 1e-3f},
                                {0.3f, 0.4f, -1.2f},    {0.3f, 0.4f, -0.7f}};
  // 1 → 6 changes y alone, 6 → 7 and 7 → 6 z alone.
  const int sequence[] = {0, 0, 0, 1, 0, 2, 3, 2, 4, 4, 5, 5, 1, 6, 7, 6};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  Points p;
  auto add_run = [&](int anchor, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
      p.add(anchors[anchor], {0.2f * u(rng), 0.2f * u(rng), 1.0f},
            {1e-2f * u(rng), 1e-2f * u(rng), 1e-3f * u(rng)});
    }
  };
  for (const int a : sequence) add_run(a, lanes);
  if (lanes > 1) {  // vectors of two anchors, split at every lane
    for (std::size_t split = 1; split < lanes; ++split) {
      add_run(split % 2 == 0 ? 0 : 1, split);
      add_run(split % 2 == 0 ? 1 : 0, lanes - split);
    }
  }
  const detail::DrawLight* light = nullptr;
  for (const detail::DrawLight& l : params.lights)
    if (light == nullptr && !l.directional) light = &l;
  if (light == nullptr) {
    ADD_FAILURE() << "the scene has no point light";
    return p;
  }
  const Points::F3 at = {light->position[0], light->position[1], light->position[2]};
  const Points::F3 lo = {light->position_lo[0], light->position_lo[1], light->position_lo[2]};
  const Points::F3 far = {0x1p41f, 0.5f, -1.0f};
  for (std::size_t i = 0; i < 4 * lanes; ++i) {
    const Points::F3 normal = {0.2f * u(rng), 0.2f * u(rng), 1.0f};
    const std::size_t kind = (i % lanes + i / lanes) % 4;  // every lane sees each kind
    if (kind == 0) p.add(at, normal, lo);
    else if (kind == 1) p.add(at, normal, {0, 0, 0});
    else if (kind == 2) p.add(far, normal, {0, 0, 0});
    else p.add(anchors[0], normal, {1e-2f * u(rng), 1e-2f * u(rng), 1e-3f * u(rng)});
  }
  return p;
}

void shade(const detail::Backend& b, const detail::Draw& draw, const Points& p, std::size_t n,
           std::vector<float> (&out)[3]) {
  const float* in[9];
  float* o[3];
  for (int k = 0; k < 9; ++k) in[k] = p.c[k].data();
  for (int k = 0; k < 3; ++k) {
    out[k].assign(n, -1.0f);
    o[k] = out[k].data();
  }
  b.shade_points(draw.key, draw.params, n, in, o);
}

TEST(ShadingKernel, APointsBitsDoNotDependOnItsVectorsOtherLanes) {
  std::size_t compared = 0;
  for (const Target target : supported_targets()) {
    const detail::Backend& b = *detail::backend_for(target);
    const std::size_t lanes = b.lanes;
    for (const int lights : {13, 17}) {
      for (const Mode mode : {Mode::accurate, Mode::fast}) {
        SCOPED_TRACE(std::string(target_name(target)) + ", " + std::to_string(lights) +
                     " lights, " + (mode == Mode::accurate ? "accurate" : "fast"));
        const model::Scene scene = lit_scene(lights);
        const detail::Frame f = detail::prepare_frame(scene, mode, &b.vertices);
        ASSERT_EQ(f.draws.size(), 1u);
        const detail::Draw& draw = f.draws[0];
        const Points points = batch(lanes, draw.params);
        std::vector<float> all[3];
        shade(b, draw, points, points.size(), all);
        for (std::size_t i = 0; i < points.size(); ++i) {
          // The point in lane 0; the other lanes another anchor (the first lane's plus 1).
          auto at = [&](int k) {  // channels k .. k + 2 of point i
            return Points::F3{points.c[k][i], points.c[k + 1][i], points.c[k + 2][i]};
          };
          Points alone;
          alone.add(at(0), at(3), at(6));
          Points::F3 other = at(0);
          other[0] += 1.0f;
          for (std::size_t l = 1; l < lanes; ++l) alone.add(other, {0, 0, 1}, {0, 0, 0});
          std::vector<float> one[3];
          shade(b, draw, alone, lanes, one);
          for (int k = 0; k < 3; ++k)
            ASSERT_TRUE(same_bits(all[k][i], one[k][0]))
                << "point " << i << " channel " << k << ": " << all[k][i] << " in the batch, "
                << one[k][0] << " alone";
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 0u);
}

TEST(ShadingKernel, TheAccurateKernelScalesExactlyWithTheScene) {
  model::Scene scene = lit_scene(0);
  scene.global_ambient = {0, 0, 0};
  scene.materials[0].ambient = {0, 0, 0};
  scene.materials[0].emission = {0, 0, 0};
  for (int i = 0; i < 6; ++i) {  // inverse-square point lights, one next to the points
    model::Light l;
    const double a = 0.9 * i, r = i == 0 ? 1e-3 : 2.0;
    l.position = {r * std::cos(a), r * std::sin(a), i == 0 ? 1e-3 : 1.5};
    l.attenuation = {model::AttenuationForm::inverse_square, 0, 0, 0, false};
    l.diffuse = {0.3, 0.3, 0.3};
    l.specular = {0.2, 0.3, 0.4};
    scene.lights.push_back(l);
  }
  std::size_t compared = 0, lit = 0;
  for (const Target target : supported_targets()) {
    SCOPED_TRACE(target_name(target));
    const detail::Backend& b = *detail::backend_for(target);
    const detail::Frame f = detail::prepare_frame(scene, Mode::accurate, &b.vertices);
    ASSERT_EQ(f.draws.size(), 1u);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    Points points;
    for (std::size_t i = 0; i < 8 * b.lanes; ++i)
      points.add({0.25f * u(rng), 0.25f * u(rng), -1.0f + 0.1f * u(rng)},
                 {0.3f * u(rng), 0.3f * u(rng), 1.0f},
                 {1e-2f * u(rng), 1e-2f * u(rng), 1e-3f * u(rng)});
    std::vector<float> base[3];
    shade(b, f.draws[0], points, points.size(), base);
    for (const int k : {-50, -45, -30, 30, 45, 55}) {  // |S − P| in range at ±30 only
      SCOPED_TRACE("scaled by 2^" + std::to_string(k));
      detail::Draw draw = f.draws[0];
      for (float& e : draw.params.eye) e = std::ldexp(e, k);
      for (detail::DrawLight& l : draw.params.lights)
        for (int c = 0; c < 3; ++c) {
          l.position[c] = std::ldexp(l.position[c], k);
          l.position_lo[c] = std::ldexp(l.position_lo[c], k);
          l.position_exact[c] = std::ldexp(l.position_exact[c], k);
        }
      Points scaled = points;
      for (const int c : {0, 1, 2, 6, 7, 8})
        for (float& x : scaled.c[c]) x = std::ldexp(x, k);
      std::vector<float> out[3];
      shade(b, draw, scaled, scaled.size(), out);
      for (int c = 0; c < 3; ++c)
        for (std::size_t i = 0; i < points.size(); ++i) {
          const float expected = std::ldexp(base[c][i], -2 * k);
          ASSERT_TRUE(same_bits(out[c][i], expected))
              << "point " << i << " channel " << c << ": " << out[c][i] << ", expected "
              << expected << " (" << base[c][i] << " unscaled)";
          ++compared;
          if (base[c][i] > 0) ++lit;
        }
    }
  }
  EXPECT_GT(compared, 0u);
  EXPECT_GT(lit, compared / 2);  // the comparison is of lit points, not of zeros
}

}  // namespace
}  // namespace shadeproof::fast::testing
