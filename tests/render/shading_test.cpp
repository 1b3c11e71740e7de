// One triangle whose pixel values are derived by hand (closed form, evaluated here in long
// double) and compared to the render at 113 bits: flat, Gouraud and Phong with one point light.
//
// Triangle p0 = (−2,−2,0), p1 = (2,−2,0), p2 = (−2,2,0) under the standard camera
// (scenes.hpp): it projects to (8,24), (24,24), (8,8), exactly on the snapping grid, and lies
// at constant depth w = 4, so perspective and screen interpolation coincide and the pixel
// centre (x+½, y+½) sees the point X = ((x+½−16)/4, (16−y−½)/4, 0) with barycentrics
// u = (X+2)/4, v = (Y+2)/4, c = (1−u−v, u, v).
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shadeproof::reference {
namespace {

using testing::base_scene;
using testing::options;
using testing::triangle_object;
using LD = long double;

struct V3 {
  LD x, y, z;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
LD dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 unit(V3 a) {
  const LD n = std::sqrt(dot(a, a));
  return {a.x / n, a.y / n, a.z / n};
}

const V3 kP[3] = {{-2, -2, 0}, {2, -2, 0}, {-2, 2, 0}};
const V3 kLight{1, 0.5L, 2};
const V3 kEye{0, 0, 4};
const V3 kN{0, 0, 1};
constexpr LD kKd[3] = {0.5L, 0.25L, 0.75L};
constexpr LD kKs = 0.3L;
constexpr LD kShininess = 8;

// Kd⊗Id·max(N·L, 0) + Ks⊗Is·max(N·H, 0)ⁿ with Id = Is = 1, no attenuation (Blinn).
LD lit(const V3& P, int channel, bool specular) {
  const V3 L = unit(kLight - P);
  const LD NoL = std::max(dot(kN, L), LD(0));
  LD I = kKd[channel] * NoL;
  if (specular && NoL > 0) {
    const V3 H = unit(L + unit(kEye - P));
    I += kKs * std::pow(std::max(dot(kN, H), LD(0)), kShininess);
  }
  return I;
}

model::Scene hand_scene(model::Shading shading) {
  model::Scene s = base_scene();
  s.lights[0].type = model::LightType::point;
  s.lights[0].position = {1, 0.5, 2};
  s.materials[0].specular = {0.3, 0.3, 0.3};
  s.materials[0].shininess = 8;
  s.materials[0].specular_model = model::SpecularModel::blinn;
  model::Object o = triangle_object({-2, -2, 0}, {2, -2, 0}, {-2, 2, 0});
  o.shading = shading;
  o.normals = model::NormalSource::vertex;  // a single face: vertex normals = face normal
  s.objects.push_back(o);
  return s;
}

struct Pixel {
  int x, y;
};
const Pixel kPixels[] = {{10, 20}, {12, 14}, {9, 22}, {15, 17}, {20, 21}};

std::array<LD, 3> barycentrics(const Pixel& p) {
  const LD X = (p.x + 0.5L - 16) / 4, Y = (16 - p.y - 0.5L) / 4;
  const LD u = (X + 2) / 4, v = (Y + 2) / 4;
  return {1 - u - v, u, v};
}

// float32 results within one unit in the last place of the long double closed form.
void expect_close(float got, LD want) {
  const float w = static_cast<float>(want);
  EXPECT_LE(std::abs(got - w), std::nextafter(std::abs(w), 1e30f) - std::abs(w))
      << "got " << got << " want " << static_cast<double>(want);
}

TEST(Shading, FlatIsLitOnceAtTheFirstVertex) {
  const model::Image img = render(hand_scene(model::Shading::flat), options(113));
  for (const Pixel& p : kPixels) {
    const std::size_t i = img.index(p.x, p.y);
    ASSERT_EQ(img.id[i], 1u);
    EXPECT_EQ(img.depth[i], 4.0f);
    expect_close(img.r[i], lit(kP[0], 0, true));
    expect_close(img.g[i], lit(kP[0], 1, true));
    expect_close(img.b[i], lit(kP[0], 2, true));
  }
}

TEST(Shading, GouraudInterpolatesTheVertexColours) {
  const model::Image img = render(hand_scene(model::Shading::gouraud), options(113));
  for (const Pixel& p : kPixels) {
    const auto c = barycentrics(p);
    ASSERT_GE(std::min({c[0], c[1], c[2]}), 0) << "pixel outside the triangle";
    const std::size_t i = img.index(p.x, p.y);
    ASSERT_EQ(img.id[i], 1u);
    for (int ch = 0; ch < 3; ++ch) {
      const LD want = c[0] * lit(kP[0], ch, true) + c[1] * lit(kP[1], ch, true) +
                      c[2] * lit(kP[2], ch, true);
      expect_close(ch == 0 ? img.r[i] : ch == 1 ? img.g[i] : img.b[i], want);
    }
  }
}

TEST(Shading, PhongLightsEveryPixel) {
  const model::Image img = render(hand_scene(model::Shading::phong), options(113));
  for (const Pixel& p : kPixels) {
    const V3 X{(p.x + 0.5L - 16) / 4, (16 - p.y - 0.5L) / 4, 0};
    const std::size_t i = img.index(p.x, p.y);
    ASSERT_EQ(img.id[i], 1u);
    expect_close(img.r[i], lit(X, 0, true));
    expect_close(img.g[i], lit(X, 1, true));
    expect_close(img.b[i], lit(X, 2, true));
  }
}

// The infinite viewer (V = −forward = (0,0,1)), a point light with inverse-square attenuation
// and per-light ambient, a directional light, global ambient and emission, Phong specular:
// I = E + Ka⊗Ia + Σ f_att{Ka⊗Ia,i + Kd⊗Id,i·max(N·L,0) + Ks⊗Is,i·max(R·V,0)ⁿ}.
TEST(Shading, InfiniteViewerAttenuationAndTwoLights) {
  model::Scene s = hand_scene(model::Shading::phong);
  s.viewer = model::Viewer::infinite;
  s.global_ambient = {0.5, 0.5, 0.5};
  s.materials[0].ambient = {0.25, 0.25, 0.25};
  s.materials[0].emission = {0.0625, 0, 0};
  s.materials[0].specular_model = model::SpecularModel::phong;
  s.lights[0].ambient = {0.5, 0.5, 0.5};
  s.lights[0].attenuation.form = model::AttenuationForm::inverse_square;
  model::Light sun;
  sun.type = model::LightType::directional;
  sun.direction = {0, -0.6, -0.8};
  sun.diffuse = {0.5, 0.5, 0.5};
  sun.specular = {0.25, 0.25, 0.25};
  s.lights.push_back(sun);
  const model::Image img = render(s, options(113));
  const V3 V{0, 0, 1};
  for (const Pixel& p : kPixels) {
    const V3 X{(p.x + 0.5L - 16) / 4, (16 - p.y - 0.5L) / 4, 0};
    const std::size_t i = img.index(p.x, p.y);
    ASSERT_EQ(img.id[i], 1u);
    const auto term = [&](const V3& L, LD Id, LD Is, int ch) {
      const LD NoL = dot(kN, L);
      LD t = kKd[ch] * Id * std::max(NoL, LD(0));
      if (NoL > 0) {
        const V3 R{2 * NoL * kN.x - L.x, 2 * NoL * kN.y - L.y, 2 * NoL * kN.z - L.z};
        t += kKs * Is * std::pow(std::max(dot(R, V), LD(0)), kShininess);
      }
      return t;
    };
    const V3 d = kLight - X;
    const LD f_att = 1 / dot(d, d);
    for (int ch = 0; ch < 3; ++ch) {
      const LD want = (ch == 0 ? 0.0625L : 0) + 0.25L * 0.5L +
                      f_att * (0.25L * 0.5L + term(unit(d), 1, 1, ch)) +
                      term(V3{0, 0.6L, 0.8L}, 0.5L, 0.25L, ch);
      expect_close(ch == 0 ? img.r[i] : ch == 1 ? img.g[i] : img.b[i], want);
    }
  }
}

// reflect·env(R_v) + refract·env(T_v) with the sky: R_v = 2(N·V)N − V, T_v by Snell with
// η = 1.5, env(d) = horizon + (zenith − horizon)·d_y above the horizon, ground below.
TEST(Shading, EnvironmentTermsOfTheSky) {
  model::Scene s = hand_scene(model::Shading::phong);
  s.lights.clear();
  s.materials[0].reflect = 0.5;
  s.materials[0].refract = 0.25;
  s.materials[0].ior = 1.5;
  s.environment.kind = model::EnvironmentKind::sky;
  s.environment.checker_cells = 0;
  const model::Image img = render(s, options(113));
  const LD zenith[3] = {0.2L, 0.4L, 0.9L}, horizon[3] = {0.9L, 0.9L, 1.0L},
           ground[3] = {0.3L, 0.25L, 0.2L};
  const auto env = [&](V3 d, int ch) {
    d = unit(d);
    return d.y >= 0 ? horizon[ch] + (zenith[ch] - horizon[ch]) * d.y : ground[ch];
  };
  int below = 0;
  for (const Pixel& p : kPixels) {
    const V3 X{(p.x + 0.5L - 16) / 4, (16 - p.y - 0.5L) / 4, 0};
    const V3 V = unit(kEye - X);
    const LD c = dot(kN, V);
    const V3 Rv{2 * c * kN.x - V.x, 2 * c * kN.y - V.y, 2 * c * kN.z - V.z};
    const LD eta = 1.5L, ct = std::sqrt(1 - (1 - c * c) / (eta * eta));
    const V3 Tv{-V.x / eta - (ct - c / eta) * kN.x, -V.y / eta - (ct - c / eta) * kN.y,
                -V.z / eta - (ct - c / eta) * kN.z};
    below += Rv.y < 0 ? 1 : 0;
    const std::size_t i = img.index(p.x, p.y);
    for (int ch = 0; ch < 3; ++ch)
      expect_close(ch == 0 ? img.r[i] : ch == 1 ? img.g[i] : img.b[i],
                   0.5L * env(Rv, ch) + 0.25L * env(Tv, ch));
  }
  EXPECT_GT(below, 0);  // both branches of the sky are used
}

TEST(Shading, BackgroundPixelsAreTheBackground) {
  model::Scene s = hand_scene(model::Shading::phong);
  s.background = {0.125, 0.25, 0.5};
  RenderLog log;
  const model::Image img = render(s, options(53), &log);
  const std::size_t i = img.index(2, 2);  // outside the triangle
  EXPECT_EQ(img.r[i], 0.125f);
  EXPECT_EQ(img.g[i], 0.25f);
  EXPECT_EQ(img.b[i], 0.5f);
  EXPECT_EQ(img.coverage[i], 0.0f);
  EXPECT_EQ(img.id[i], 0u);
  EXPECT_TRUE(std::isinf(img.depth[i]));
  // Covered: centres with x ≥ 8, y ≤ 23 and x < y — a centre with x = y lies on the edge
  // (24,24)→(8,8), which goes up the image: neither top nor left, so it is excluded. Rows
  // y = 9..23 hold y − 8 pixels: Σ = 120.
  EXPECT_EQ(log.covered_pixels, 120u);
  EXPECT_EQ(img.id[img.index(12, 12)], 0u);
  EXPECT_EQ(img.id[img.index(11, 12)], 1u);
  EXPECT_EQ(log.triangles, 1u);
  EXPECT_EQ(log.scalar, "double");
  EXPECT_EQ(log.precision_bits, 53);
}

}  // namespace
}  // namespace shadeproof::reference
