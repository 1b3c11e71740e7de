// The Phong model's terms, attenuation and Cook–Torrance at chosen angles, at every scalar
// type; the microfacet distributions' normalisation by quadrature at double.
#include "shadeproof/formulas/attenuation.hpp"
#include "shadeproof/formulas/cook_torrance.hpp"
#include "shadeproof/formulas/lighting.hpp"
#include "test_support.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <limits>

namespace shadeproof::formulas::testing {
namespace {

template <class S>
class Lighting : public ScalarTest<S> {};
TYPED_TEST_SUITE(Lighting, AllScalars, ScalarName);

// The unit vector at angle θ from +z in the xz plane, θ given by its cosine.
template <class S>
Vec3<S> at_cos(const S& c) {
  using std::sqrt;
  return Vec3<S>(sqrt(S(S(1) - c * c)), S(0), c);
}

TYPED_TEST(Lighting, LambertAtChosenAngles) {
  using S = TypeParam;
  const Vec3<S> N = vec<S>(0, 0, 1);
  EXPECT_EQ(lambert(N, N), S(1));
  EXPECT_TRUE(near_rel(lambert(N, at_cos(S(0.5))), S(0.5), tolerance<S>(1), S(0)));  // 60°
  EXPECT_EQ(lambert(N, vec<S>(1, 0, 0)), S(0));                                        // 90°
  EXPECT_EQ(lambert(N, at_cos(S(-0.5))), S(0));                                        // 120°
  // max(L · N, 0)(L_d ⊗ M_d) at 60°.
  const Vec3<S> d = diffuse(vec<S>(0.5, 0.25, 1), vec<S>(1, 2, 0.5), N, at_cos(S(0.5)));
  EXPECT_TRUE(near_vec(d, vec<S>(0.25, 0.25, 0.25), tolerance<S>(2), S(0)));
  EXPECT_EQ(ambient(vec<S>(0.5, 0.25, 1), vec<S>(1, 2, 0.5)), vec<S>(0.5, 0.5, 0.5));
}

TYPED_TEST(Lighting, PowerHasZeroToTheZeroEqualToOne) {
  using S = TypeParam;
  EXPECT_EQ(power(S(0), S(0)), S(1));
  EXPECT_EQ(power(S(0.25), S(0)), S(1));
  EXPECT_EQ(power(S(0), S(2)), S(0));
  EXPECT_TRUE(near_rel(power(S(0.5), S(3)), S(0.125), tolerance<S>(2), S(0)));
  EXPECT_TRUE(near_rel(power(S(2), S(10)), S(1024), tolerance<S>(2), S(0)));
}

TYPED_TEST(Lighting, PhongAndBlinnAtChosenAngles) {
  using S = TypeParam;
  using std::sqrt;
  const Vec3<S> N = vec<S>(0, 0, 1);
  // V · R = cos 60° = ½: (½)³.
  EXPECT_TRUE(near_rel(phong_specular(N, at_cos(S(0.5)), S(3)), S(0.125), tolerance<S>(8), S(0)));
  EXPECT_EQ(phong_specular(N, at_cos(S(-0.5)), S(3)), S(0));
  EXPECT_EQ(phong_specular(N, at_cos(S(-0.5)), S(0)), S(1));  // 0⁰ = 1
  // H of L = +x and V = +y is (1, 1, 0)/√2; N = +x gives N · H = cos 45°, squared ½.
  const Vec3<S> H = blinn_halfway(vec<S>(1, 0, 0), vec<S>(0, 1, 0));
  const S k = S(1) / sqrt(S(2));
  EXPECT_TRUE(near_vec(H, Vec3<S>(k, k, S(0)), tolerance<S>(2), S(0)));
  EXPECT_TRUE(near_rel(blinn_specular(vec<S>(1, 0, 0), H, S(2)), S(0.5), tolerance<S>(8), S(0)));
  EXPECT_EQ(blinn_specular(vec<S>(-1, 0, 0), H, S(2)), S(0));
  // factor·(L_s ⊗ M_s), scalar and per channel.
  EXPECT_EQ(specular(vec<S>(1, 0.5, 0.25), vec<S>(2, 2, 4), S(0.5)), vec<S>(1, 0.5, 0.5));
  EXPECT_EQ(specular(vec<S>(1, 0.5, 0.25), vec<S>(2, 2, 4), vec<S>(0.5, 1, 2)),
            vec<S>(1, 1, 2));
}

TYPED_TEST(Lighting, AttenuationFormsAtChosenDistances) {
  using S = TypeParam;
  EXPECT_EQ(attenuation_inverse_square(S(2)), S(0.25));
  EXPECT_EQ(attenuation_inverse_square(S(0)), std::numeric_limits<S>::infinity());
  // 1/(1 + 0.5·2 + 0.25·4) = 1/3.
  EXPECT_TRUE(near_rel(attenuation_polynomial(S(2), S(1), S(0.5), S(0.25)), S(1) / S(3),
                       tolerance<S>(1), S(0)));
  // min(1/(0.25), 1) = 1; far away the clamp does nothing.
  EXPECT_EQ(attenuation_clamped(S(0), S(0.25), S(0), S(0)), S(1));
  EXPECT_EQ(attenuation_clamped(S(10), S(1), S(0), S(1)), S(1) / S(101));
  model::Attenuation a;
  EXPECT_EQ(attenuation(a, S(7)), S(1));
  a.form = model::AttenuationForm::inverse_square;
  EXPECT_EQ(attenuation(a, S(4)), S(0.0625));
  a.form = model::AttenuationForm::polynomial;
  a.k0 = 0.25;
  a.k1 = 0.0;
  a.k2 = 0.0;
  EXPECT_EQ(attenuation(a, S(3)), S(4));
  a.clamp = true;
  EXPECT_EQ(attenuation(a, S(3)), S(1));
}

TYPED_TEST(Lighting, MicrofacetDistributionsAtClosedForms) {
  using S = TypeParam;
  using std::exp;
  const S pi = boost::math::constants::pi<S>();
  const S m = S(0.25);
  // N · H = 1: Beckmann 1/(π m²), GGX 1/(π α²).
  EXPECT_TRUE(near_rel(beckmann_D(S(1), m), S(S(1) / (pi * m * m)), tolerance<S>(4), S(0)));
  EXPECT_TRUE(near_rel(ggx_D(S(1), m), S(S(1) / (pi * m * m)), tolerance<S>(4), S(0)));
  // cos²α = ½ (tan²α = 1): Beckmann exp(−1/m²)/(π m² ¼); GGX α²/(π(½(α² − 1) + 1)²).
  const S c = S(1) / boost::math::constants::root_two<S>();
  EXPECT_TRUE(near_rel(beckmann_D(c, m), S(exp(S(-16)) * S(4) / (pi * m * m)), tolerance<S>(128),
                       S(0)));
  const S t = S(S(0.5) * (m * m - S(1)) + S(1));
  EXPECT_TRUE(near_rel(ggx_D(c, m), S(m * m / (pi * t * t)), tolerance<S>(16), S(0)));
  // GGX with α = 1 is uniform, 1/π.
  EXPECT_TRUE(near_rel(ggx_D(S(0.3), S(1)), S(S(1) / pi), tolerance<S>(4), S(0)));
}

TYPED_TEST(Lighting, GeometricAttenuationIsAtMostOne) {
  using S = TypeParam;
  EXPECT_EQ(cook_torrance_G(S(1), S(1), S(1), S(1)), S(1));
  // Masking: 2(N·H)(N·V)/(V·H) = 2·1·0.25/1 = 0.5.
  EXPECT_EQ(cook_torrance_G(S(1), S(0.25), S(1), S(1)), S(0.5));
  Inputs in(0x5eed0003);
  for (int i = 0; i < 64; ++i) {
    const Vec3<S> N = vec<S>(0, 0, 1);
    const Vec3<S> L = normalize(from_double<S>(in.hemisphere()));
    const Vec3<S> V = normalize(from_double<S>(in.hemisphere()));
    const Vec3<S> H = blinn_halfway(L, V);
    const S G = cook_torrance_G(dot(N, H), dot(N, V), dot(N, L), dot(V, H));
    EXPECT_LE(G, S(1)) << i;
    EXPECT_GE(G, S(0)) << i;
  }
}

TYPED_TEST(Lighting, FresnelAtNormalAndGrazingIncidence) {
  using S = TypeParam;
  using std::ldexp;
  const S f0 = S(1) / S(25);  // 0.04 in S (the double 0.04 is not 1/25)
  // Schlick: F(1) = F0 exactly ((1 − c)⁵ = 0), F(0) = F0 + (1 − F0) = 1.
  EXPECT_EQ(fresnel_schlick(f0, S(1)), f0);
  EXPECT_TRUE(near_rel(fresnel_schlick(f0, S(0)), S(1), tolerance<S>(1), S(0)));
  // η from F0 = 0.04 is 1.5; the exact form at c = 1 gives F0 back, at c = 0 exactly 1.
  const S eta = eta_from_f0(f0);
  EXPECT_TRUE(near_rel(eta, S(1.5), tolerance<S>(4), S(0)));
  EXPECT_TRUE(near_rel(fresnel_exact(eta, S(1)), f0, tolerance<S>(32), S(0)));
  EXPECT_EQ(fresnel_exact(eta, S(0)), S(1));
  // c → 0: F → 1 (for η = 1.5, F ≈ 1 − 2.6c near 0).
  const S c = ldexp(S(1), -20);
  EXPECT_TRUE(near_rel(fresnel_exact(eta, c), S(1), S(S(8) * c), S(0)));
  EXPECT_LT(fresnel_exact(eta, c), S(1));
  // Schlick and exact agree at c = 1.
  EXPECT_TRUE(near_rel(fresnel_schlick(f0, S(1)), fresnel_exact(eta, S(1)), tolerance<S>(32),
                       S(0)));
}

TYPED_TEST(Lighting, CookTorranceSpecularOfSymmetricDirections) {
  using S = TypeParam;
  const S pi = boost::math::constants::pi<S>();
  const Vec3<S> N = vec<S>(0, 0, 1);
  CookTorranceParams<S> p{S(0.5), model::Distribution::beckmann, model::FresnelForm::schlick,
                          vec<S>(0.04, 0.5, 0.9)};
  // L = N = V: H = N, D = 1/(π m²), G = 1, F = F0: factor F0/(4π m²).
  const Vec3<S> f = cook_torrance_specular(N, N, N, p);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(near_rel(f[i], S(p.f0[i] / (S(4) * pi * p.roughness * p.roughness)),
                         tolerance<S>(16), S(0)))
        << i;
  }
  // L and V mirrored about N at 60°: H = N, N·L = N·V = V·H = ½, G = 1,
  // factor = D·F/(4·½·½)·½ = ½ D F = F/(2π m²) with F = Schlick at c = ½ (F0 + (1 − F0)/32).
  const Vec3<S> L = at_cos(S(0.5));
  const Vec3<S> V(-L.x(), L.y(), L.z());
  const Vec3<S> g = cook_torrance_specular(N, L, V, p);
  for (int i = 0; i < 3; ++i) {
    const S F = p.f0[i] + (S(1) - p.f0[i]) / S(32);
    EXPECT_TRUE(near_rel(g[i], S(F / (S(2) * pi * S(0.25))), tolerance<S>(64), S(0))) << i;
  }
  // GGX at N·H = 1: D = 1/(π α²), the same factor as Beckmann there.
  p.distribution = model::Distribution::ggx;
  EXPECT_TRUE(near_vec(cook_torrance_specular(N, N, N, p), f, tolerance<S>(16), S(0)));
  // Light or viewer below the surface: 0.
  const Vec3<S> below = vec<S>(0, 0, -1);
  EXPECT_EQ(cook_torrance_specular(N, below, N, p), vec<S>(0, 0, 0));
  EXPECT_EQ(cook_torrance_specular(N, N, below, p), vec<S>(0, 0, 0));
}

// ∫ D(h)(N · h) dω_h = 2π ∫₀^{π/2} D(cos θ) cos θ sin θ dθ = 1 for a normalised distribution.
// Adaptive Gauss–Kronrod at double (its nodes avoid θ = π/2, where Beckmann's cos⁴ is 0).
double projected_integral(double (*D)(const double&, const double&), double roughness) {
  const auto integrand = [&](double theta) {
    const double c = std::cos(theta);
    return D(c, roughness) * c * std::sin(theta);
  };
  const double pi = boost::math::constants::pi<double>();
  return 2.0 * pi *
         boost::math::quadrature::gauss_kronrod<double, 61>::integrate(integrand, 0.0, pi / 2, 15,
                                                                        1e-13);
}

TEST(MicrofacetNormalisation, BeckmannAndGgxIntegrateToOne) {
  for (const double r : {0.05, 0.1, 0.3, 0.6, 1.0}) {
    EXPECT_NEAR(projected_integral(&beckmann_D<double>, r), 1.0, 1e-10) << "Beckmann m = " << r;
    EXPECT_NEAR(projected_integral(&ggx_D<double>, r), 1.0, 1e-10) << "GGX α = " << r;
  }
}

}  // namespace
}  // namespace shadeproof::formulas::testing
