// The formula hook: each formula with an input-independent contract, on every target and in
// both modes, against a double-precision evaluation at seeded random inputs in its domain.
#include "test_scenes.hpp"

#include "shadeproof/fast/test_hooks.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

namespace shadeproof::fast::testing {
namespace {

using hooks::Formula;

double ulps(float got, double want) {  // in units of the float spacing at want
  const float w = static_cast<float>(want);
  const double spacing = std::nextafter(std::abs(w), INFINITY) - std::abs(w);
  return std::abs(static_cast<double>(got) - want) / spacing;
}

struct Case {
  Formula formula;
  std::function<double(const double*)> exact;  // output 0 from the inputs
  double lo, hi;                               // every input uniform in [lo, hi]
};

class HooksTest : public TargetTest {};

TEST_P(HooksTest, FixedBoundsHold) {
  const Case cases[] = {
      {Formula::reciprocal_sqrt, [](const double* x) { return 1 / std::sqrt(x[0]); }, 1e-3, 1e3},
      {Formula::reciprocal, [](const double* x) { return 1 / x[0]; }, 1e-3, 1e3},
      {Formula::difference_of_products,
       [](const double* x) { return x[0] * x[1] - x[2] * x[3]; }, -2, 2},
      {Formula::fresnel_schlick,
       [](const double* x) { return 0.04 + 0.96 * std::pow(1 - x[0], 5); }, 0.5, 1},
  };
  std::mt19937 rng(12345);
  const std::size_t n = 20000;
  for (const Case& c : cases) {
    const auto& info = hooks::formulas().at(static_cast<std::size_t>(c.formula));
    std::uniform_real_distribution<double> u(c.lo, c.hi);
    std::vector<std::vector<float>> in(static_cast<std::size_t>(info.inputs), std::vector<float>(n));
    for (auto& v : in)
      for (float& x : v) x = static_cast<float>(u(rng));
    std::vector<float> out(n);
    std::vector<const float*> ip;
    for (auto& v : in) ip.push_back(v.data());
    float* op[1] = {out.data()};
    const float params[4] = {0.04f, 0, 0, 0};
    for (Mode mode : {Mode::accurate, Mode::fast}) {
      hooks::evaluate(c.formula, GetParam(), mode, n, ip.data(), op, params);
      double worst = 0;
      for (std::size_t i = 0; i < n; ++i) {
        double x[4];
        for (int k = 0; k < info.inputs; ++k) x[k] = in[static_cast<std::size_t>(k)][i];
        const double want = c.exact(x);
        if (c.formula == Formula::difference_of_products && std::abs(want) < 1e-3) continue;
        worst = std::max(worst, ulps(out[i], want));
      }
      const double bound = mode == Mode::accurate ? info.max_ulp_accurate : info.max_ulp_fast;
      EXPECT_LE(worst, bound + 0.5) << info.name << " mode " << int(mode);  // + output rounding
    }
  }
}

// One object of a diffuse, emitting material (Kd = (0.5, 0.25, 1), E = (0.25, 0.5, 0)) under
// one directional light along −z (L = (0, 0, 1), Id = (1, 1, 0.5)), infinite viewer.
model::Scene lit_emitting_scene() {
  model::Scene scene;
  scene.path = "hooks_test";
  scene.viewer = model::Viewer::infinite;
  scene.materials.emplace_back();
  scene.materials[0].diffuse = {0.5, 0.25, 1};
  scene.materials[0].emission = {0.25, 0.5, 0};
  scene.objects.emplace_back();
  model::Light light;
  light.type = model::LightType::directional;
  light.direction = {0, 0, -1};
  light.diffuse = {1, 1, 0.5};
  scene.lights.push_back(light);
  return scene;
}

// hooks::shade runs the draw's own kernel with the frame's parameters: a light along N on a
// diffuse material with emission gives E + Kd⊗Id exactly (every product and sum exact).
TEST_P(HooksTest, ShadeIsTheLightingEquationOfTheScene) {
  model::Scene scene = lit_emitting_scene();
  const float P[3] = {0, 0, -1}, N[3] = {0, 0, 2};  // N as given; the kernel normalises it
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    float rgb[3] = {-1, -1, -1};
    hooks::shade(scene, GetParam(), mode, P, N, rgb);
    EXPECT_EQ(rgb[0], 0.75f);
    EXPECT_EQ(rgb[1], 0.75f);
    EXPECT_EQ(rgb[2], 0.5f);
  }
  scene.lights[0].direction = {0, 0, 1};  // behind the surface: emission only
  float rgb[3];
  hooks::shade(scene, GetParam(), Mode::accurate, P, N, rgb);
  EXPECT_EQ(rgb[0], 0.25f);
  EXPECT_EQ(rgb[2], 0.0f);
}

// Beyond the polynomial's float range the attenuation is its limit in both modes: the fast
// mode's reciprocal estimate must not be spoilt by its Newton step (0·∞, −∞).
TEST_P(HooksTest, AttenuationAtTheEndsOfTheRangeIsItsLimit) {
  const float dist[2] = {3.73871526e-22f, 2.68196368e+28f};  // d² underflows / overflows
  const float* in[1] = {dist};
  float out[2] = {-1, -1};
  float* op[1] = {out};
  const float unclamped[4] = {0, 0, 1, INFINITY}, clamped[4] = {0, 0, 1, 1};
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    hooks::evaluate(Formula::attenuation, GetParam(), mode, 2, in, op, unclamped);
    EXPECT_EQ(out[0], INFINITY) << "mode " << int(mode);  // 1/d², d² below the subnormals
    EXPECT_GE(out[1], 0.0f) << "mode " << int(mode);      // 1/d² ≈ 1.4e-57 → 0
    EXPECT_LE(out[1], 1e-37f) << "mode " << int(mode);
    hooks::evaluate(Formula::attenuation, GetParam(), mode, 2, in, op, clamped);
    EXPECT_EQ(out[0], 1.0f) << "mode " << int(mode);
    EXPECT_LE(out[1], 1e-37f) << "mode " << int(mode);
  }
}

// (1 − δ)ⁿ against long double at seeded δ in [0, 1), uniform and log-uniform down to 2⁻²⁴:
// integer n by squaring, in double, ≤ 0.5 + n·2⁻²⁹ ulp (subnormal results in ulp of their
// spacing), except the fast mode's n < 2¹⁰, in float: ≤ 0.5 + (exp((2n − 1)·2⁻²⁴) − 1)·2²⁴ ulp,
// and exactly 0 where fl(1 − δ) is at or below the floor 2^(−120/n) (exponent.hpp); other n,
// accurate ≤ 3 + 2|n·log1p(−δ)| ulp (PowOneMinus). δ = 0 gives 1 and δ ≥ 1 gives 0 in both modes.
TEST_P(HooksTest, PowOneMinusHoldsItsBounds) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uniform(0, 1), exponent(-24, 0);
  const std::size_t count = 4096;
  std::vector<float> delta(count), out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double t = i % 2 == 0 ? uniform(rng) : std::pow(2.0, exponent(rng));
    delta[i] = std::min(static_cast<float>(t), 1.0f - 0x1p-24f);
  }
  delta[0] = 0, delta[1] = 1, delta[2] = 1.5f;
  const float* in[1] = {delta.data()};
  float* op[1] = {out.data()};
  for (double n : {1.0, 2.0, 40.0, 1000.0, 100000.0, 40.5}) {
    const bool integer = n != 40.5;
    const float params[4] = {static_cast<float>(n), 0, 0, 0};
    const double floor = std::exp2(-120.0 / n);
    for (Mode mode : {Mode::accurate, Mode::fast}) {
      const bool in_float = mode == Mode::fast && integer && n < 1024;
      if (!integer && mode == Mode::fast) continue;  // no stated bound
      hooks::evaluate(Formula::pow_one_minus, GetParam(), mode, count, in, op, params);
      EXPECT_EQ(out[0], 1.0f) << "n " << n << " mode " << int(mode);
      EXPECT_EQ(out[1], 0.0f) << "n " << n << " mode " << int(mode);
      EXPECT_EQ(out[2], 0.0f) << "n " << n << " mode " << int(mode);
      double worst = 0;  // measured/bound
      std::size_t flushed = 0, checked = 0;
      for (std::size_t i = 3; i < count; ++i) {
        const float x_float = 1.0f - delta[i];
        if (in_float && double(x_float) <= floor) {
          // Within one float of the floor either side may be taken; below it, 0 exactly.
          if (x_float < std::nextafter(static_cast<float>(floor), 0.0f)) {
            EXPECT_EQ(out[i], 0.0f) << "n " << n << " delta " << delta[i];
            ++flushed;
          }
          continue;
        }
        const long double x = 1.0L - static_cast<long double>(delta[i]);
        const auto want = static_cast<double>(std::pow(x, static_cast<long double>(n)));
        double bound = 3 + 2 * std::abs(n * std::log1p(-double(delta[i])));
        if (integer)
          bound = in_float ? 0.5 + std::expm1((2 * n - 1) * 0x1p-24) * 0x1p24
                           : 0.5 + n * 0x1p-29;
        worst = std::max(worst, ulps(out[i], want) / bound);
        ++checked;
      }
      EXPECT_LE(worst, 1.0) << "n " << n << " mode " << int(mode);
      EXPECT_GT(checked, count / 8) << "n " << n << " mode " << int(mode);
      if (in_float && n >= 40) {
        EXPECT_GT(flushed, 0u) << "n " << n;
      }
    }
  }
}

// The kernels raise several lights' δ together (PowOneMinusOfEach): the same bits as
// PowOneMinus one vector at a time, in both modes, for every kind of n (squared in float,
// in double, by exp and log) and every δ, including 0, 1, beyond 1, negative and NaN, with
// the four streams all different.
TEST_P(HooksTest, PowOneMinusOfFourIsPowOneMinusBitForBit) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> uniform(-0.01f, 1.2f);
  const std::size_t count = 1024;
  std::vector<float> delta[4], grouped[4], single(count);
  for (auto& v : delta) {
    v.resize(count);
    for (float& x : v) x = uniform(rng);
    v[0] = 0, v[1] = 1, v[2] = 1.5f, v[3] = std::nanf(""), v[4] = 1 - 0x1p-24f, v[5] = 0x1p-30f;
  }
  std::rotate(delta[1].begin(), delta[1].begin() + 3, delta[1].end());  // not lane-aligned alike
  for (auto& v : grouped) v.resize(count);
  const float* in4[4] = {delta[0].data(), delta[1].data(), delta[2].data(), delta[3].data()};
  float* out4[4] = {grouped[0].data(), grouped[1].data(), grouped[2].data(), grouped[3].data()};
  for (Mode mode : {Mode::fast, Mode::accurate})
    for (double n : {1.0, 2.0, 3.0, 40.0, 1000.0, 1023.0, 1024.0, 1e5, 40.5, 0x1p21}) {
      for (auto& v : grouped) std::fill(v.begin(), v.end(), -1.0f);
      const float params[4] = {static_cast<float>(n), 0, 0, 0};
      hooks::evaluate(Formula::pow_one_minus_of_four, GetParam(), mode, count, in4, out4, params);
      for (int k = 0; k < 4; ++k) {
        const float* in1[1] = {delta[k].data()};
        float* out1[1] = {single.data()};
        hooks::evaluate(Formula::pow_one_minus, GetParam(), mode, count, in1, out1, params);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < count; ++i)
          differ += std::memcmp(&grouped[k][i], &single[i], sizeof(float)) != 0;
        EXPECT_EQ(differ, 0u) << "mode " << int(mode) << " n " << n << " stream " << k;
      }
      EXPECT_EQ(grouped[0][0], 1.0f) << "mode " << int(mode) << " n " << n;  // δ = 0
      EXPECT_EQ(grouped[0][1], 0.0f) << "mode " << int(mode) << " n " << n;  // δ = 1
      EXPECT_EQ(grouped[0][2], 0.0f) << "mode " << int(mode) << " n " << n;  // δ > 1
      EXPECT_EQ(grouped[2][3], 0.0f) << "mode " << int(mode) << " n " << n;  // NaN gives 0
    }
}

// The kernels shade four or more lights in groups (of eight, then four, then one by one): every
// light counted once, with its own terms. Each light's contribution is measured alone (the
// one-light kernel, ungrouped) against the unlit point; their sum must give the many-light
// shade, to the roundings of the sums (a light missed or counted twice is ≥ 0.02 off).
TEST_P(HooksTest, GroupedLightsSumAsTheLightsAlone) {
  model::Scene scene = lit_emitting_scene();
  scene.materials[0].specular = {0.5, 0.25, 0.125};
  scene.materials[0].shininess = 20;
  const float P[3] = {0, 0, -1}, N[3] = {0.125f, -0.25f, 2};
  std::vector<model::Light> lights;
  for (int j = 0; j < 13; ++j) {
    model::Light light;
    light.type = model::LightType::directional;
    const double a = 0.4 * j, tilt = 0.05 + 0.06 * j;  // all in front of the surface
    light.direction = model::Vec3(-std::sin(tilt) * std::cos(a), -std::sin(tilt) * std::sin(a),
                                  -std::cos(tilt));
    light.diffuse = {0.02 + 0.01 * j, 0.03 + 0.005 * j, 0.1 - 0.005 * j};
    light.specular = {0.04 + 0.01 * (j % 5), 0.05, 0.02 + 0.01 * j};
    light.ambient = {0.002 * j, 0.001, 0};
    lights.push_back(light);
  }
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    scene.lights.clear();
    float base[3];
    hooks::shade(scene, GetParam(), mode, P, N, base);
    std::vector<std::array<double, 3>> alone;
    for (const model::Light& light : lights) {
      scene.lights = {light};
      float rgb[3];
      hooks::shade(scene, GetParam(), mode, P, N, rgb);
      alone.push_back({double{rgb[0]} - double{base[0]}, double{rgb[1]} - double{base[1]},
                       double{rgb[2]} - double{base[2]}});
      EXPECT_GT(alone.back()[0], 0.02) << "mode " << int(mode);
    }
    for (std::size_t count : {4u, 5u, 8u, 12u, 13u}) {
      scene.lights.assign(lights.begin(), lights.begin() + static_cast<std::ptrdiff_t>(count));
      float rgb[3];
      hooks::shade(scene, GetParam(), mode, P, N, rgb);
      for (int c = 0; c < 3; ++c) {
        double want = base[c];
        for (std::size_t j = 0; j < count; ++j) want += alone[j][static_cast<std::size_t>(c)];
        EXPECT_NEAR(rgb[c], want, 1e-5) << "mode " << int(mode) << " lights " << count << " channel " << c;
      }
    }
  }
}

// A non-finite normal gives a NaN pixel (counted by the render as non-finite), not the
// emission colour that max(N·L, 0) = 0 would leave.
TEST_P(HooksTest, ShadeOfANonFiniteNormalIsNaN) {
  model::Scene scene = lit_emitting_scene();
  scene.materials[0].specular = {0.5, 0.5, 0.5};
  scene.materials[0].shininess = 20;
  const float P[3] = {0, 0, -1};
  const float bad[3][3] = {{NAN, 0, 1}, {0, INFINITY, 1}, {0, 0, -INFINITY}};
  for (const auto& N : bad)
    for (Mode mode : {Mode::accurate, Mode::fast}) {
      float rgb[3] = {0, 0, 0};
      hooks::shade(scene, GetParam(), mode, P, N, rgb);
      for (float c : rgb) EXPECT_TRUE(std::isnan(c)) << "mode " << int(mode) << " N " << N[0] << " " << N[1] << " " << N[2];
    }
}

// One point of `formula` (inputs x, outputs y) on the test's target.
void evaluate_one(Formula formula, Target target, Mode mode, const std::vector<float>& x,
                  std::vector<float>& y) {
  std::vector<const float*> in;
  for (const float& v : x) in.push_back(&v);
  std::vector<float*> out;
  for (float& v : y) out.push_back(&v);
  hooks::evaluate(formula, target, mode, 1, in.data(), out.data());
}

// Σ bᵢaᵢ of products and partial sums that are all exact: the exact value, in both modes.
TEST_P(HooksTest, BarycentricLerpOfExactTermsIsExact) {
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    std::vector<float> y(1);
    evaluate_one(Formula::barycentric_lerp, GetParam(), mode, {0.25f, 0.5f, 0.25f, 4, 8, -2}, y);
    EXPECT_EQ(y[0], 4.5f);
    evaluate_one(Formula::barycentric_lerp, GetParam(), mode, {0.25f, 0.5f, 0.25f, 4, NAN, -2}, y);
    EXPECT_TRUE(std::isnan(y[0]));
  }
}

// b′ᵢ = qᵢ·(1/Σq) with Σq a power of two: every weight exact.
TEST_P(HooksTest, PerspectiveWeightsOverAPowerOfTwoAreExact) {
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    std::vector<float> b(3);
    evaluate_one(Formula::perspective_weights, GetParam(), mode, {1, 2, 5, 8}, b);
    EXPECT_EQ(b, (std::vector<float>{0.125f, 0.25f, 0.625f}));
    evaluate_one(Formula::perspective_weights, GetParam(), mode, {3, 0, 1, 4}, b);
    EXPECT_EQ(b, (std::vector<float>{0.75f, 0, 0.25f}));
  }
}

// Three equal normals give the normal itself, renormalised (as the normalize hook does it, bit
// for bit); collinear ones whose sum is exactly (0, 0, 1) give (0, 0, 1) in accurate mode.
TEST_P(HooksTest, PhongNormalOfEqualAndCollinearNormals) {
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    std::vector<float> n(3), unit(3);
    evaluate_one(Formula::phong_normal, GetParam(), mode,
                 {0.1f, 0.2f, 0.7f, 0.6f, 0, 0.8f, 0.6f, 0, 0.8f, 0.6f, 0, 0.8f}, n);
    evaluate_one(Formula::normalize, GetParam(), mode, {0.6f, 0, 0.8f}, unit);
    EXPECT_EQ(n, unit) << "mode " << int(mode);
    evaluate_one(Formula::phong_normal, GetParam(), mode,
                 {0.5f, 0.25f, 0.25f, 0, 0, 1, 0, 0, 0.5f, 0, 0, 1.5f}, n);
    EXPECT_EQ(n[0], 0.0f);
    EXPECT_EQ(n[1], 0.0f);
    if (mode == Mode::accurate) {
      EXPECT_EQ(n[2], 1.0f);
    }
  }
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(HooksTest);

// hooks::face_normal is the fast path's own: (p1 − p0)×(p2 − p0)/|…| in double, so the unit
// axis for a right triangle in a coordinate plane, its opposite when the winding is reversed,
// and 0 for a degenerate triangle.
TEST(Hooks, FaceNormalOfRightAndDegenerateTriangles) {
  const model::Vec3 p0(1, 1, 1), p1(3, 1, 1), p2(1, 4, 1);
  EXPECT_EQ(hooks::face_normal(p0, p1, p2), model::Vec3(0, 0, 1));
  EXPECT_EQ(hooks::face_normal(p0, p2, p1), model::Vec3(0, 0, -1));
  EXPECT_EQ(hooks::face_normal(p0, p1, model::Vec3(5, 1, 1)), model::Vec3(0, 0, 0));
}

// hooks::vertex_normals is the fast path's own vertex normal: a flat square fan around a
// vertex has the normal of its plane, with every weighting.
TEST(Hooks, VertexNormalsOfAFlatFan) {
  model::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  for (auto w : {model::VertexWeighting::average, model::VertexWeighting::area,
                 model::VertexWeighting::angle}) {
    const auto n = hooks::vertex_normals(mesh.positions, mesh, w);
    ASSERT_EQ(n.size(), 5u);
    EXPECT_EQ(n[0], model::Vec3(0, 0, 1));
  }
}

}  // namespace
}  // namespace shadeproof::fast::testing
