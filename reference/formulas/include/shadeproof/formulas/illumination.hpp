// The direct illumination model (lecture: "Direct Illumination Model", "Multiple Light
// Sources", "Emissive illumination"):
//   I = E + K_a⊗I_a + Σ_i f_att(d_i){K_a⊗I_a,i + K_d⊗I_d,i max(N · L_i, 0) + K_s⊗I_s,i spec_i}
// with spec_i = 0 when N · L_i ≤ 0 and otherwise Phong, Blinn or Cook–Torrance
// (docs/conventions.md, "The lighting equation").
#pragma once

#include "shadeproof/formulas/cook_torrance.hpp"
#include "shadeproof/formulas/lighting.hpp"
#include "shadeproof/formulas/reflection.hpp"
#include "shadeproof/model/scene.hpp"

#include <span>
#include <type_traits>

namespace shadeproof::formulas {

template <class S>
struct MaterialTerms {
  Vec3<S> Ka, Kd, Ks, E;
  S shininess;
  model::SpecularModel model = model::SpecularModel::blinn;
  CookTorranceParams<S> ct;
};

// One light as seen from the shaded point: L the unit vector P → light, f_att already
// evaluated (1 for directional lights), the light's ambient, diffuse and specular colours.
template <class S>
struct LightAtPoint {
  Vec3<S> L;
  S f_att;
  Vec3<S> Ia, Id, Is;
};

namespace detail {
template <class S>
bool all_zero(const Vec3<S>& v) {
  return v.x() == S(0) && v.y() == S(0) && v.z() == S(0);
}
}  // namespace detail

// Emissive illumination I_e = E.
template <class S>
Vec3<S> emission(const Vec3<S>& E) {
  return E;
}

// spec per channel for the material's model, 0 when N · L ≤ 0:
// Phong max(R · V, 0)^n with R = 2(N · L)N − L; Blinn max(N · H, 0)^n with
// H = (L + V)/|L + V|; Cook–Torrance D·G·F/(4(N · L)(N · V))·(N · L); none 0.
template <class S>
Vec3<S> specular_factor(const MaterialTerms<S>& m, const Vec3<S>& N, const Vec3<S>& V,
                        const Vec3<S>& L) {
  const Vec3<S> zero(S(0), S(0), S(0));
  if (dot(N, L) <= S(0)) return zero;
  switch (m.model) {
    case model::SpecularModel::none: return zero;
    case model::SpecularModel::phong: {
      const S f = phong_specular(reflect(L, N), V, m.shininess);
      return Vec3<S>(f, f, f);
    }
    case model::SpecularModel::blinn: {
      const S f = blinn_specular(N, blinn_halfway(L, V), m.shininess);
      return Vec3<S>(f, f, f);
    }
    case model::SpecularModel::cook_torrance: return cook_torrance_specular(N, L, V, m.ct);
  }
  return zero;
}

// One light's term f_att(d){K_a⊗I_a,i + K_d⊗I_d,i max(N · L, 0) + K_s⊗I_s,i spec}, the three
// colours summed in that order. A term whose coefficients are all zero is not computed (for
// finite inputs its value would be exactly 0).
template <class S>
Vec3<S> light_term(const MaterialTerms<S>& m, const Vec3<S>& N, const Vec3<S>& V,
                   const LightAtPoint<S>& light) {
  Vec3<S> sum(S(0), S(0), S(0));
  if (!detail::all_zero(m.Ka) && !detail::all_zero(light.Ia)) sum = ambient(m.Ka, light.Ia);
  if (!detail::all_zero(m.Kd) && !detail::all_zero(light.Id))
    sum = Vec3<S>(sum + diffuse(m.Kd, light.Id, N, light.L));
  if (!detail::all_zero(m.Ks) && !detail::all_zero(light.Is) &&
      m.model != model::SpecularModel::none)
    sum = Vec3<S>(sum + specular(m.Ks, light.Is, specular_factor(m, N, V, light.L)));
  return scale(light.f_att, sum);
}

// The lecture's multiple light sources Σ_{i=0}^{m−1} f_att(d_i){…}, summed in the order given.
template <class S>
Vec3<S> multiple_lights_sum(const MaterialTerms<S>& m, const Vec3<S>& N, const Vec3<S>& V,
                            std::type_identity_t<std::span<const LightAtPoint<S>>> lights) {
  Vec3<S> sum(S(0), S(0), S(0));
  for (const LightAtPoint<S>& light : lights) sum = Vec3<S>(sum + light_term(m, N, V, light));
  return sum;
}

// I = E + K_a⊗I_a + Σ_i f_att(d_i){…}, added in that order. N, V unit; V toward the viewer.
// The caller flips N for two-sided lighting before calling.
template <class S>
Vec3<S> direct_illumination(const MaterialTerms<S>& m, const Vec3<S>& Ia_global,
                            const Vec3<S>& N, const Vec3<S>& V,
                            std::type_identity_t<std::span<const LightAtPoint<S>>> lights) {
  Vec3<S> I = emission(m.E);
  if (!detail::all_zero(m.Ka) && !detail::all_zero(Ia_global))
    I = Vec3<S>(I + ambient(m.Ka, Ia_global));
  return Vec3<S>(I + multiple_lights_sum(m, N, V, lights));
}

}  // namespace shadeproof::formulas
