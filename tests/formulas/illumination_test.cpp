// The direct illumination model on a hand-computed scene point, the scanline Gouraud
// interpolation against barycentric interpolation, and the sky environment, at every
// scalar type.
#include "shadeproof/formulas/environment.hpp"
#include "shadeproof/formulas/illumination.hpp"
#include "shadeproof/formulas/interpolation.hpp"
#include "test_support.hpp"

#include <array>
#include <vector>

namespace shadeproof::formulas::testing {
namespace {

template <class S>
class Illumination : public ScalarTest<S> {};
TYPED_TEST_SUITE(Illumination, AllScalars, ScalarName);

template <class S>
Vec3<S> zero3() {
  return Vec3<S>(S(0), S(0), S(0));
}

// (a, b, c)/den, exact decimals' nearest values in S (the doubles 0.1, 0.01, … are not).
template <class S>
Vec3<S> ratios(int a, int b, int c, int den) {
  return Vec3<S>(S(S(a) / S(den)), S(S(b) / S(den)), S(S(c) / S(den)));
}

// N = V = +z. Light 1 straight above (f_att ½, ambient 0.1, white); light 2 at 60° in the xz
// plane (f_att ¼, diffuse (1, ½, 0), specular 2); light 3 below the surface (f_att 1, ambient
// 0.5 only counts). Material Ka 0.2, Kd 0.5, Ks 0.5, E (0.01, 0.02, 0.03), n = 2; global
// ambient (0.1, 0.2, 0.3).
template <class S>
struct HandScene {
  MaterialTerms<S> m;
  Vec3<S> Ia_global = ratios<S>(1, 2, 3, 10);
  Vec3<S> N = vec<S>(0, 0, 1);
  std::vector<LightAtPoint<S>> lights;

  explicit HandScene(model::SpecularModel specular_model) {
    using std::sqrt;
    m = MaterialTerms<S>{ratios<S>(2, 2, 2, 10), vec<S>(0.5, 0.5, 0.5), vec<S>(0.5, 0.5, 0.5),
                         ratios<S>(1, 2, 3, 100), S(2), specular_model,
                         CookTorranceParams<S>{S(0.5), model::Distribution::beckmann,
                                               model::FresnelForm::schlick, zero3<S>()}};
    const Vec3<S> L2(sqrt(S(3)) / S(2), S(0), S(0.5));
    lights = {{N, S(0.5), ratios<S>(1, 1, 1, 10), vec<S>(1, 1, 1), vec<S>(1, 1, 1)},
              {L2, S(0.25), zero3<S>(), vec<S>(1, 0.5, 0), vec<S>(2, 2, 2)},
              {vec<S>(0, 0, -1), S(1), vec<S>(0.5, 0.5, 0.5), vec<S>(1, 1, 1), vec<S>(1, 1, 1)}};
  }
  Vec3<S> evaluate() const { return direct_illumination(m, Ia_global, N, N, lights); }
};

// By hand: E + Ka⊗Ia = (0.03, 0.06, 0.09). Light 1: ½{0.02 + 0.5 + 0.5·1} = 0.51. Light 3:
// 1·{0.1} = 0.1 (below: no diffuse, no specular). Light 2: diffuse ½·(0.5, 0.25, 0);
// Blinn: H = (√3/2, 0, 3/2)/√3, N·H = √3/2, squared ¾, times Ks⊗Is = 1: 0.75; so
// ¼{(0.25, 0.125, 0) + 0.75} = (0.25, 0.21875, 0.1875). Phong: R = (−√3/2, 0, ½), R·V = ½,
// squared ¼: ¼{(0.25, 0.125, 0) + 0.25} = (0.125, 0.09375, 0.0625).
TYPED_TEST(Illumination, TwoLightsEmissionAndAmbientByHand) {
  using S = TypeParam;
  const S tol = tolerance<S>(16);
  EXPECT_TRUE(near_vec(HandScene<S>(model::SpecularModel::blinn).evaluate(),
                       ratios<S>(89000, 88875, 88750, 100000), tol, S(0)));
  EXPECT_TRUE(near_vec(HandScene<S>(model::SpecularModel::phong).evaluate(),
                       ratios<S>(76500, 76375, 76250, 100000), tol, S(0)));
  // No specular model: light 1 ½{0.52}, light 2 ¼(0.25, 0.125, 0), light 3 0.1.
  EXPECT_TRUE(near_vec(HandScene<S>(model::SpecularModel::none).evaluate(),
                       ratios<S>(45250, 45125, 45000, 100000), tol, S(0)));
}

TYPED_TEST(Illumination, SkippedTermsGiveTheSameResult) {
  using S = TypeParam;
  HandScene<S> blinn(model::SpecularModel::blinn);
  HandScene<S> none(model::SpecularModel::none);
  blinn.m.Ks = zero3<S>();  // computed-and-zero would give exactly the same value
  EXPECT_EQ(blinn.evaluate(), none.evaluate());
  // Nothing but emission.
  HandScene<S> dark(model::SpecularModel::blinn);
  dark.m.Ka = dark.m.Kd = dark.m.Ks = zero3<S>();
  EXPECT_EQ(dark.evaluate(), dark.m.E);
  EXPECT_EQ(emission(dark.m.E), dark.m.E);
  // The sum over lights is the sum of the light terms, in order.
  const HandScene<S> h(model::SpecularModel::blinn);
  Vec3<S> sum = zero3<S>();
  for (const auto& light : h.lights) sum = Vec3<S>(sum + light_term(h.m, h.N, h.N, light));
  EXPECT_EQ(multiple_lights_sum(h.m, h.N, h.N, h.lights), sum);
}

TYPED_TEST(Illumination, CookTorranceInTheSum) {
  using S = TypeParam;
  const S pi = boost::math::constants::pi<S>();
  // One light straight above, f_att 1, only the specular term: Ks⊗Is·F0/(4π m²).
  HandScene<S> h(model::SpecularModel::cook_torrance);
  h.m.Ka = h.m.Kd = h.m.E = zero3<S>();
  h.m.ct.f0 = vec<S>(0.04, 0.5, 0.9);
  h.lights = {{h.N, S(1), zero3<S>(), zero3<S>(), vec<S>(1, 1, 1)}};
  const Vec3<S> I = h.evaluate();
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(near_rel(I[i], S(S(0.5) * h.m.ct.f0[i] / (S(4) * pi * S(0.25))), tolerance<S>(16),
                         S(0)));
  }
}

// Barycentric coordinates of p in (a, b, c) by signed areas (independent of the scanline).
template <class S>
std::array<S, 3> barycentrics(const std::array<S, 2>& a, const std::array<S, 2>& b,
                              const std::array<S, 2>& c, const std::array<S, 2>& p) {
  const auto area = [](const std::array<S, 2>& u, const std::array<S, 2>& v,
                       const std::array<S, 2>& w) {
    return S((v[0] - u[0]) * (w[1] - u[1]) - (w[0] - u[0]) * (v[1] - u[1]));
  };
  const S A = area(a, b, c);
  return {S(area(p, b, c) / A), S(area(a, p, c) / A), S(area(a, b, p) / A)};
}

TYPED_TEST(Illumination, ScanlineGouraudEqualsBarycentricInterpolation) {
  using S = TypeParam;
  Inputs in(0x5eed0004);
  for (int trial = 0; trial < 64; ++trial) {
    // Vertex 1 on top, 2 and 3 below it; a scanline y_s between; x_p between the edges.
    const std::array<S, 2> v1{from_double<S>(in.uniform(0, 10)), from_double<S>(in.uniform(0, 2))};
    const std::array<S, 2> v2{from_double<S>(in.uniform(-10, 0)), from_double<S>(in.uniform(6, 8))};
    const std::array<S, 2> v3{from_double<S>(in.uniform(10, 20)), from_double<S>(in.uniform(6, 8))};
    const S ys = from_double<S>(in.uniform(2.5, 5.5));
    const Vec3<S> I1 = from_double<S>(Eigen::Vector3d(in.uniform(0, 1), in.uniform(0, 1), in.uniform(0, 1)));
    const Vec3<S> I2 = from_double<S>(Eigen::Vector3d(in.uniform(0, 1), in.uniform(0, 1), in.uniform(0, 1)));
    const Vec3<S> I3 = from_double<S>(Eigen::Vector3d(in.uniform(0, 1), in.uniform(0, 1), in.uniform(0, 1)));
    // The edges' x at y_s, by the same interpolation applied to x.
    const S xa = gouraud_scanline_a(v1[0], v2[0], v1[1], v2[1], ys);
    const S xb = gouraud_scanline_b(v1[0], v3[0], v1[1], v3[1], ys);
    const S xp = S(xa + (xb - xa) * from_double<S>(in.uniform(0, 1)));
    const Vec3<S> Ia = gouraud_scanline_a(I1, I2, v1[1], v2[1], ys);
    const Vec3<S> Ib = gouraud_scanline_b(I1, I3, v1[1], v3[1], ys);
    const Vec3<S> Ip = gouraud_scanline_p(Ia, Ib, xa, xb, xp);
    const auto b = barycentrics(v1, v2, v3, {xp, ys});
    EXPECT_TRUE(near_vec(Ip, barycentric_affine(b[0], b[1], b[2], I1, I2, I3), tolerance<S>(256),
                         S(1)))
        << trial;
    // At vertex 1 (y_s = y_1) the edge values are I1 exactly.
    EXPECT_EQ(gouraud_scanline_a(I1, I2, v1[1], v2[1], v1[1]), I1);
    EXPECT_EQ(gouraud_scanline_b(I1, I3, v1[1], v3[1], v1[1]), I1);
    // At x_p = x_b, I_p = I_b exactly; at x_p = x_a, I_a up to the rounding of Ib − (Ib − Ia).
    EXPECT_EQ(gouraud_scanline_p(Ia, Ib, xa, xb, xb), Ib);
    EXPECT_TRUE(near_vec(gouraud_scanline_p(Ia, Ib, xa, xb, xa), Ia, tolerance<S>(2), S(1)));
    // Barycentric interpolation is exact at the vertices.
    EXPECT_EQ(barycentric_affine(S(1), S(0), S(0), I1, I2, I3), I1);
    EXPECT_EQ(barycentric_affine(S(0), S(1), S(0), I1, I2, I3), I2);
    EXPECT_EQ(barycentric_affine(S(0), S(0), S(1), I1, I2, I3), I3);
  }
  // Dyadic data: every step exact, so the scanline gives the exact value.
  // y1 = 0, y2 = 4, ys = 1: t = ¼; I_a = 1 − (1 − 3)·¼ = 1.5. y3 = 8: I_b = 2 − (2 − 6)/8 = 2.5.
  const S Ia = gouraud_scanline_a(S(1), S(3), S(0), S(4), S(1));
  const S Ib = gouraud_scanline_b(S(2), S(6), S(0), S(8), S(1));
  EXPECT_EQ(Ia, S(1.5));
  EXPECT_EQ(Ib, S(2.5));
  EXPECT_EQ(gouraud_scanline_p(Ia, Ib, S(0), S(4), S(1)), S(1.75));  // 2.5 − 1·¾
}

TYPED_TEST(Illumination, PerspectiveWeightsPhongNormalAndLerp) {
  using S = TypeParam;
  // b = (½, ¼, ¼), w = (1, 2, 4): b/w = (½, ⅛, 1/16), Σ = 11/16 → (8, 2, 1)/11.
  const auto p = perspective_weights(S(0.5), S(0.25), S(0.25), S(1), S(2), S(4));
  EXPECT_TRUE(near_rel(p[0], S(S(8) / S(11)), tolerance<S>(2), S(0)));
  EXPECT_TRUE(near_rel(p[1], S(S(2) / S(11)), tolerance<S>(2), S(0)));
  EXPECT_TRUE(near_rel(p[2], S(S(1) / S(11)), tolerance<S>(2), S(0)));
  // Equal depths change nothing.
  const auto q = perspective_weights(S(0.5), S(0.25), S(0.25), S(3), S(3), S(3));
  EXPECT_TRUE(near_rel(q[0], S(0.5), tolerance<S>(4), S(0)));
  EXPECT_TRUE(near_rel(q[1], S(0.25), tolerance<S>(4), S(0)));
  // The interpolated normal is renormalised: halfway between +x and +y is (1, 1, 0)/√2.
  using std::sqrt;
  const S k = S(1) / sqrt(S(2));
  EXPECT_TRUE(near_vec(phong_normal(S(0.5), S(0.5), S(0), vec<S>(1, 0, 0), vec<S>(0, 1, 0),
                                    vec<S>(0, 0, 1)),
                       Vec3<S>(k, k, S(0)), tolerance<S>(2), S(0)));
  EXPECT_EQ(phong_normal(S(0), S(0), S(1), vec<S>(1, 0, 0), vec<S>(0, 1, 0), vec<S>(0, 0, 1)),
            vec<S>(0, 0, 1));
  // lerp: exact at both ends even where a + t(b − a) is not.
  const S a = S(0.1), b = S(1e8);
  EXPECT_EQ(lerp(a, b, S(0)), a);
  EXPECT_EQ(lerp(a, b, S(1)), b);
  EXPECT_EQ(lerp(S(1), S(3), S(0.5)), S(2));
  EXPECT_EQ(lerp(vec<S>(1, 2, 3), vec<S>(3, 4, 5), S(0.5)), vec<S>(2, 3, 4));
}

TYPED_TEST(Illumination, SkyAboveAndCheckerBelowTheHorizon) {
  using S = TypeParam;
  using std::cos;
  using std::sin;
  model::Environment env;
  env.kind = model::EnvironmentKind::sky;
  const Vec3<S> zenith = from_double<S>(env.zenith), horizon = from_double<S>(env.horizon);
  // y = 1: horizon + (zenith − horizon), zenith up to two roundings; d is normalised first.
  EXPECT_TRUE(near_vec(environment(vec<S>(0, 1, 0), env), zenith, tolerance<S>(2), S(1)));
  EXPECT_EQ(environment(vec<S>(0, 5, 0), env), environment(vec<S>(0, 1, 0), env));
  EXPECT_EQ(environment(vec<S>(1, 0, 0), env), horizon);
  const Vec3<S> mid = environment(vec<S>(0, 1, 1), env);  // y = 1/√2
  using std::sqrt;
  EXPECT_TRUE(near_vec(mid, Vec3<S>(horizon + Vec3<S>(zenith - horizon) / sqrt(S(2))),
                       tolerance<S>(8), S(1)));
  // Below: the cell (k, j) with φ, θ at cell centres has parity k + j; φ < 0 counts from −1.
  const S pi = boost::math::constants::pi<S>();
  const int n = env.checker_cells;
  for (int k = -n; k < n; ++k) {
    for (int j = n / 2; j < n; ++j) {
      const S phi = (S(k) + S(0.5)) * pi / S(n);
      const S theta = (S(j) + S(0.5)) * pi / S(n);
      const Vec3<S> d(cos(phi) * sin(theta), cos(theta), sin(phi) * sin(theta));
      const bool odd = ((k + j) % 2 + 2) % 2 == 1;
      EXPECT_EQ(sky(d, env), from_double<S>(odd ? env.checker : env.ground)) << k << "," << j;
    }
  }
  env.checker_cells = 0;
  EXPECT_EQ(sky(vec<S>(0.3, -0.5, 0.2), env), from_double<S>(env.ground));
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const Vec3<S> undefined = sky(Vec3<S>(nan, S(-1), S(0)), env);
  EXPECT_TRUE(undefined.x() != undefined.x());
  env.kind = model::EnvironmentKind::none;
  EXPECT_EQ(environment(vec<S>(0, 1, 0), env), zero3<S>());
}

}  // namespace
}  // namespace shadeproof::formulas::testing
