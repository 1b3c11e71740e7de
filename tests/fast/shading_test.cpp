// One-triangle scenes with pixel values derived by hand from the lecture's formulas (in
// double, here in the test), for each shading mode and specular model.
#include "test_scenes.hpp"

#include <cmath>

namespace shadeproof::fast::testing {
namespace {

using model::Vec3;

constexpr int kSize = 32;
// Float32 shading of O(1) values: a few roundings per term. 16 ulp of 1 = 1.9e-6.
constexpr double kTolerance = 2e-6;

// The square [−1, 1]² on z = 0 seen face-on (N = +z), as one big triangle covering the
// whole image: vertices (−1, −1), (3, −1), (−1, 3).
model::Scene facing_triangle(const model::Material& m, model::Shading shading) {
  model::Scene s = square_view_scene(kSize);
  s.materials.push_back(m);
  s.objects.push_back(mesh_object({{-1, -1, 0}, {3, -1, 0}, {-1, 3, 0}}, {{0, 1, 2}}, shading));
  return s;
}

model::Light directional(const Vec3& towards_light) {
  model::Light l;
  l.type = model::LightType::directional;
  l.direction = -towards_light.normalized();
  return l;
}

// L = (0, 0.6, 0.8), V = (0, 0, 1) (infinite viewer), N = (0, 0, 1): N·L = 0.8,
// R = 2(N·L)N − L = (0, −0.6, 0.8), R·V = 0.8; H = (0, 1, 3)/√10, N·H = V·H = 3/√10.
constexpr double kNoL = 0.8;
const double kNoH = 3 / std::sqrt(10.0);

class ShadingTest : public TargetTest {
 protected:
  void expect_everywhere(const model::Scene& s, const Vec3& rgb, Mode mode = Mode::accurate) {
    const model::Image image = render(s, options(mode));
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
      ASSERT_EQ(image.coverage[i], 1.0f);
      ASSERT_NEAR(image.r[i], rgb[0], kTolerance * std::max(1.0, rgb[0])) << "pixel " << i;
      ASSERT_NEAR(image.g[i], rgb[1], kTolerance * std::max(1.0, rgb[1])) << "pixel " << i;
      ASSERT_NEAR(image.b[i], rgb[2], kTolerance * std::max(1.0, rgb[2])) << "pixel " << i;
    }
  }
  model::Material lit_material(model::SpecularModel model) {
    model::Material m;
    m.diffuse = {0.5, 0.25, 0.125};
    m.specular = {0.5, 0.5, 0.5};
    m.ambient = {0.1, 0.2, 0.3};
    m.emission = {0.01, 0.02, 0.03};
    m.shininess = 2;
    m.specular_model = model;
    return m;
  }
  model::Scene lit_scene(const model::Material& m, model::Shading shading) {
    model::Scene s = facing_triangle(m, shading);
    s.global_ambient = {0.5, 0.5, 0.5};
    s.lights.push_back(directional({0, 0.6, 0.8}));
    s.lights[0].ambient = {0.2, 0.2, 0.2};
    return s;
  }
  // E + Ka·Ia + Ka·Ia,1 + Kd·Id·(N·L) + Ks·Is·spec
  static Vec3 expected(const model::Material& m, double spec) {
    Vec3 out;
    for (int c = 0; c < 3; ++c)
      out[c] = m.emission[c] + m.ambient[c] * 0.5 + m.ambient[c] * 0.2 + m.diffuse[c] * kNoL +
               m.specular[c] * spec;
    return out;
  }
};

TEST_P(ShadingTest, BlinnOnEveryShadingMode) {
  const auto m = lit_material(model::SpecularModel::blinn);
  const double spec = kNoH * kNoH;  // n = 2: (N·H)² = 0.9
  for (auto shading : {model::Shading::flat, model::Shading::gouraud, model::Shading::phong}) {
    SCOPED_TRACE(static_cast<int>(shading));
    expect_everywhere(lit_scene(m, shading), expected(m, spec));
    expect_everywhere(lit_scene(m, shading), expected(m, spec), Mode::fast);
  }
}

TEST_P(ShadingTest, Phong) {
  const auto m = lit_material(model::SpecularModel::phong);
  expect_everywhere(lit_scene(m, model::Shading::phong), expected(m, 0.64));  // (R·V)² = 0.64
}

TEST_P(ShadingTest, ShininessZeroGivesOne) {
  auto m = lit_material(model::SpecularModel::blinn);
  m.shininess = 0;
  expect_everywhere(lit_scene(m, model::Shading::phong), expected(m, 1.0));
}

// Cook–Torrance: D·G·F/(4 N·V) with N·V = 1, G = min(1, 2, 1.6) = 1.
double beckmann(double c, double m) {
  const double tan2 = (1 - c * c) / (c * c);
  return std::exp(-tan2 / (m * m)) / (M_PI * m * m * std::pow(c, 4));
}
double ggx(double c, double a) {
  const double k = c * c * (a * a - 1) + 1;
  return a * a / (M_PI * k * k);
}
double schlick(double c, double f0) { return f0 + (1 - f0) * std::pow(1 - c, 5); }
double fresnel_exact(double c, double eta) {
  const double g = std::sqrt(eta * eta - 1 + c * c);
  const double a = (g - c) / (g + c), b = (c * (g + c) - 1) / (c * (g - c) + 1);
  return 0.5 * a * a * (1 + b * b);
}

TEST_P(ShadingTest, CookTorranceEachDistributionAndFresnel) {
  for (auto dist : {model::Distribution::beckmann, model::Distribution::ggx})
    for (auto fresnel : {model::FresnelForm::schlick, model::FresnelForm::exact}) {
      auto m = lit_material(model::SpecularModel::cook_torrance);
      m.cook_torrance.roughness = 0.5;
      m.cook_torrance.distribution = dist;
      m.cook_torrance.fresnel = fresnel;
      m.cook_torrance.f0 = {0.04, 0.04, 0.04};  // η = 1.2/0.8 = 1.5
      const double D = dist == model::Distribution::ggx ? ggx(kNoH, 0.5) : beckmann(kNoH, 0.5);
      const double F = fresnel == model::FresnelForm::exact ? fresnel_exact(kNoH, 1.5)
                                                            : schlick(kNoH, 0.04);
      SCOPED_TRACE(static_cast<int>(dist) * 2 + static_cast<int>(fresnel));
      expect_everywhere(lit_scene(m, model::Shading::phong), expected(m, D * F / 4));
    }
}

// Gouraud and Phong against per-vertex normals n0 = +z, n1 = (0.6, 0, 0.8),
// n2 = (0, 0.28, 0.96), diffuse only, L = +z: at barycentrics (b0, b1, b2) Gouraud gives
// Kd·Σ bᵢ(nᵢ·L), Phong Kd·(N·L)/|N| with N = Σ bᵢnᵢ. The triangle lies in z = 0 facing the
// camera, so perspective and screen weights coincide. In both windings (Gouraud and Phong; a
// flat face's normal turns with its winding): the set-up orients every triangle one way, so
// a triangle listed the other way round has its corners 1 and 2 exchanged, and its attributes
// must follow them; the three normals light their corners differently, so that an exchange
// shows.
TEST_P(ShadingTest, GouraudAndPhongInterpolateAsDerived) {
  model::Material m;
  m.diffuse = {1, 0.5, 0.25};
  m.specular_model = model::SpecularModel::none;
  const Vec3 normal[3] = {{0, 0, 1}, {0.6, 0, 0.8}, {0, 0.28, 0.96}};
  for (const bool reversed : {false, true}) {
    for (auto shading : {model::Shading::gouraud, model::Shading::phong, model::Shading::flat}) {
      if (reversed && shading == model::Shading::flat) continue;
      SCOPED_TRACE(reversed ? "corners listed 0, 2, 1" : "corners listed 0, 1, 2");
      model::Scene s = facing_triangle(m, shading);
      if (reversed) s.objects[0].mesh.triangles = {{0, 2, 1}};
      s.objects[0].normals = model::NormalSource::file;
      s.objects[0].mesh.file_normals = {normal[0], normal[1], normal[2]};
      s.lights.push_back(directional({0, 0, 1}));
      const model::Image image = render(s, options());
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          const Vec3 p = world_at_screen(x + 0.5, y + 0.5, kSize);
          const double b1 = (p.x() + 1) / 4, b2 = (p.y() + 1) / 4, b0 = 1 - b1 - b2;
          const Vec3 n = b0 * normal[0] + b1 * normal[1] + b2 * normal[2];
          double lit = 1;  // flat: the face normal +z
          if (shading == model::Shading::gouraud)  // Σ bᵢ(nᵢ·L), L = +z
            lit = b0 * normal[0].z() + b1 * normal[1].z() + b2 * normal[2].z();
          if (shading == model::Shading::phong) lit = n.z() / n.norm();
          const std::size_t i = image.index(x, y);
          ASSERT_NEAR(image.r[i], lit, kTolerance) << x << "," << y << " mode " << int(shading);
          ASSERT_NEAR(image.b[i], 0.25 * lit, kTolerance) << x << "," << y;
        }
    }
  }
}

// A point light with each attenuation form: Kd·(N·L)·f_att(d), d = |S − P|.
TEST_P(ShadingTest, PointLightAttenuationForms) {
  model::Material m;
  m.diffuse = {1, 1, 1};
  m.specular_model = model::SpecularModel::none;
  const Vec3 S(0.2, -0.1, 0.7);
  struct Case {
    model::AttenuationForm form;
    double k0, k1, k2;
    bool clamp;
  };
  for (const Case& c : {Case{model::AttenuationForm::none, 1, 0, 0, false},
                        Case{model::AttenuationForm::inverse_square, 1, 0, 0, false},
                        Case{model::AttenuationForm::polynomial, 0.3, 0.4, 0.5, false},
                        Case{model::AttenuationForm::polynomial, 0.3, 0.4, 0.5, true}}) {
    model::Scene s = facing_triangle(m, model::Shading::phong);
    model::Light l;
    l.position = S;
    l.attenuation = {c.form, c.k0, c.k1, c.k2, c.clamp};
    s.lights.push_back(l);
    const model::Image image = render(s, options());
    for (int y = 0; y < kSize; y += 3)
      for (int x = 0; x < kSize; x += 3) {
        const Vec3 p = world_at_screen(x + 0.5, y + 0.5, kSize);
        const double d = (S - p).norm();
        double att = 1;
        if (c.form == model::AttenuationForm::inverse_square) att = 1 / (d * d);
        if (c.form == model::AttenuationForm::polynomial)
          att = 1 / (c.k0 + c.k1 * d + c.k2 * d * d);
        if (c.clamp) att = std::min(att, 1.0);
        const double want = (S - p).normalized().z() * att;
        ASSERT_NEAR(image.g[image.index(x, y)], want, kTolerance * std::max(1.0, want))
            << x << "," << y << " form " << int(c.form) << " clamp " << c.clamp;
      }
  }
}

// Environment reflection with a local viewer: R_v = 2(N·V)N − V, env(R_v) on the sky's
// upper half is horizon + (zenith − horizon)·R_v.y.
TEST_P(ShadingTest, EnvironmentReflectionLocalViewer) {
  model::Material m;
  m.specular_model = model::SpecularModel::none;
  m.reflect = 0.5;
  model::Scene s = facing_triangle(m, model::Shading::phong);
  s.viewer = model::Viewer::local;
  s.environment.kind = model::EnvironmentKind::sky;
  s.environment.checker_cells = 0;
  const model::Image image = render(s, options());
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Vec3 p = world_at_screen(x + 0.5, y + 0.5, kSize);
      const Vec3 v = (s.camera.eye - p).normalized();
      const Vec3 r = 2 * v.z() * Vec3(0, 0, 1) - v;
      const auto& e = s.environment;
      const Vec3 env = r.y() >= 0 ? Vec3(e.horizon + (e.zenith - e.horizon) * r.y()) : e.ground;
      if (std::abs(r.y()) < 1e-6) continue;  // the horizon: either side is right
      const std::size_t i = image.index(x, y);
      ASSERT_NEAR(image.r[i], 0.5 * env[0], kTolerance) << x << "," << y;
      ASSERT_NEAR(image.b[i], 0.5 * env[2], kTolerance) << x << "," << y;
    }
}

// Refraction at normal incidence passes straight through: T_v = −V; with an infinite viewer
// V = +z, so T_v = −z: y = 0, the horizon colour. Past the critical angle (η < 1, grazing
// view) total internal reflection gives R_v instead.
TEST_P(ShadingTest, RefractionAndTotalInternalReflection) {
  model::Material m;
  m.specular_model = model::SpecularModel::none;
  m.refract = 1;
  m.ior = 1.5;
  model::Scene s = facing_triangle(m, model::Shading::phong);
  s.environment.kind = model::EnvironmentKind::sky;
  expect_everywhere(s, s.environment.horizon);
  // Tilted view of a plane: cos θi = N·V = 0.6 (sin² = 0.64), η = 0.5: k = 1 − 0.64/0.25 < 0,
  // so T_v = R_v = 2(0.6)N − V. With N = +z tilted toward +y: R_v.y = −V.y + 1.2 N.y.
  const Vec3 n(0, 0.8, 0.6), v(0, 0, 1);
  s.objects[0].normals = model::NormalSource::file;
  s.objects[0].mesh.file_normals = {n, n, n};
  s.materials[0].ior = 0.5;
  const Vec3 r = 2 * n.dot(v) * n - v;
  const auto& e = s.environment;
  expect_everywhere(s, e.horizon + (e.zenith - e.horizon) * r.y());
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(ShadingTest);

}  // namespace
}  // namespace shadeproof::fast::testing
