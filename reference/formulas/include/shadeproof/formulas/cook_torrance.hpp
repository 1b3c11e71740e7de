// The Cook–Torrance microfacet specular term (lecture: "Microfacet Model"; R. L. Cook and
// K. E. Torrance, "A Reflectance Model for Computer Graphics", ACM TOG 1(1), 1982), with the
// GGX distribution (Walter et al., EGSR 2007) and Schlick's Fresnel approximation (Schlick,
// Computer Graphics Forum 13(3), 1994). Arguments are named after the dot products they are:
// NoH = N · H, VoH = V · H, …
#pragma once

#include "shadeproof/formulas/lighting.hpp"
#include "shadeproof/model/scene.hpp"

#include <boost/math/constants/constants.hpp>

#include <algorithm>

namespace shadeproof::formulas {

// Beckmann's distribution D = exp(−tan²α/m²)/(π m² cos⁴α), cos α = N · H,
// tan²α = (1 − cos²α)/cos²α. Domain NoH ∈ (0, 1], m > 0; normalised so that
// ∫ D(h)(N · h) dω_h = 1 over the hemisphere. NoH = 0 gives NaN (0/0); written as the paper
// does, so m → 0 underflows (0·∞ in the log domain is the stable rewrite, not used here).
template <class S>
S beckmann_D(const S& NoH, const S& m) {
  using std::exp;
  const S cos2 = NoH * NoH;
  const S tan2 = (S(1) - cos2) / cos2;
  const S m2 = m * m;
  return exp(-tan2 / m2) / (boost::math::constants::pi<S>() * m2 * (cos2 * cos2));
}

// GGX (Trowbridge–Reitz) D = α²/(π((N · H)²(α² − 1) + 1)²). NoH ∈ [0, 1], α ∈ (0, 1];
// ∫ D(h)(N · h) dω_h = 1. At α = 1 it is 1/π everywhere.
template <class S>
S ggx_D(const S& NoH, const S& alpha) {
  const S a2 = alpha * alpha;
  const S t = NoH * NoH * (a2 - S(1)) + S(1);
  return a2 / (boost::math::constants::pi<S>() * (t * t));
}

// The geometric attenuation (masking and shadowing) of Cook and Torrance:
// G = min(1, 2(N · H)(N · V)/(V · H), 2(N · H)(N · L)/(V · H)). Domain: all four in (0, 1];
// then 0 ≤ G ≤ 1. VoH = 0 gives +inf/NaN quotients; min keeps 1 for +inf.
template <class S>
S cook_torrance_G(const S& NoH, const S& NoV, const S& NoL, const S& VoH) {
  using std::min;
  const S masking = S(2) * NoH * NoV / VoH;
  const S shadowing = S(2) * NoH * NoL / VoH;
  return min(S(1), min(masking, shadowing));
}

// Schlick's Fresnel F = F0 + (1 − F0)(1 − c)⁵, c = V · H ∈ [0, 1], F0 ∈ [0, 1]. F(1) = F0,
// F(0) = 1 (exact in floating point as well).
template <class S>
S fresnel_schlick(const S& F0, const S& c) {
  using std::pow;
  return F0 + (S(1) - F0) * S(pow(S(1) - c, S(5)));
}

// The relative index of refraction whose normal-incidence reflectance is f0:
// f0 = ((η − 1)/(η + 1))²  ⇔  η = (1 + √f0)/(1 − √f0). f0 ∈ [0, 1); f0 = 1 gives +inf.
template <class S>
S eta_from_f0(const S& f0) {
  using std::sqrt;
  const S r = sqrt(f0);
  return (S(1) + r) / (S(1) - r);
}

// The exact Fresnel reflectance of unpolarised light at a dielectric (Cook–Torrance eq. in
// the paper's appendix), c = V · H, g = √(η² − 1 + c²):
//   F = ½ ((g − c)/(g + c))² (1 + ((c(g + c) − 1)/(c(g − c) + 1))²).
// η ≥ 1 (as from eta_from_f0), c ∈ [0, 1]: F(c = 1) = ((η − 1)/(η + 1))² = F0, F → 1 as
// c → 0. η < 1 with c below the critical angle gives NaN (√ of a negative): TIR is not
// modelled here. η = 1, c = 0 gives 0/0.
template <class S>
S fresnel_exact(const S& eta, const S& c) {
  using std::sqrt;
  const S g = sqrt(eta * eta - S(1) + c * c);
  const S a = (g - c) / (g + c);
  const S b = (c * (g + c) - S(1)) / (c * (g - c) + S(1));
  return a * a * (S(1) + b * b) / S(2);
}

template <class S>
struct CookTorranceParams {
  S roughness;  // Beckmann m or GGX α, in (0, 1]
  model::Distribution distribution = model::Distribution::beckmann;
  model::FresnelForm fresnel = model::FresnelForm::schlick;
  Vec3<S> f0;  // normal-incidence reflectance per channel, in [0, 1)
};

// The Cook–Torrance specular factor per channel, D·G·F/(4(N · L)(N · V))·(N · L), with
// H = (L + V)/|L + V| and F at c = V · H, η_λ = eta_from_f0(F0_λ) for the exact form.
// 0 when N · L ≤ 0 or N · V ≤ 0 (the light or the viewer below the surface). Unit N, L, V.
template <class S>
Vec3<S> cook_torrance_specular(const Vec3<S>& N, const Vec3<S>& L, const Vec3<S>& V,
                               const CookTorranceParams<S>& p) {
  const S NoL = dot(N, L);
  const S NoV = dot(N, V);
  if (NoL <= S(0) || NoV <= S(0)) return Vec3<S>(S(0), S(0), S(0));  // NaN falls through
  const Vec3<S> H = blinn_halfway(L, V);
  const S NoH = dot(N, H);
  const S VoH = dot(V, H);
  const S D = p.distribution == model::Distribution::ggx ? ggx_D(NoH, p.roughness)
                                                         : beckmann_D(NoH, p.roughness);
  const S G = cook_torrance_G(NoH, NoV, NoL, VoH);
  Vec3<S> factor;
  for (int i = 0; i < 3; ++i) {
    const S F = p.fresnel == model::FresnelForm::exact ? fresnel_exact(eta_from_f0(p.f0[i]), VoH)
                                                       : fresnel_schlick(p.f0[i], VoH);
    factor[i] = D * G * F / (S(4) * NoL * NoV) * NoL;
  }
  return factor;
}

}  // namespace shadeproof::formulas
