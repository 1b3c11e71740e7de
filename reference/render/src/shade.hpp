// Shading a surface point with the formulas library only (docs/conventions.md, "The lighting
// equation", "Environment terms", "Shading"). Nothing here re-derives a formula: it gathers
// the vectors of the conventions and calls the lecture's functions.
#pragma once

#include "scene_s.hpp"

#include "shadeproof/formulas/attenuation.hpp"
#include "shadeproof/formulas/environment.hpp"
#include "shadeproof/formulas/illumination.hpp"
#include "shadeproof/formulas/interpolation.hpp"
#include "shadeproof/formulas/reflection.hpp"
#include "shadeproof/formulas/vectors.hpp"

#include <array>
#include <span>
#include <vector>

namespace shadeproof::reference {

// V: unit P → eye (local viewer) or −forward (infinite viewer).
template <class S>
Vec3<S> view_vector(const SceneS<S>& sc, const Vec3<S>& P) {
  if (sc.scene->viewer == model::Viewer::infinite) return Vec3<S>(-sc.camera.forward);
  return formulas::normalize(Vec3<S>(sc.camera.eye - P));
}

// The lights as seen from P: L unit P → light (directional: −direction), f_att(|S − P|)
// (directional: 1). `scratch` is reused so the hot loop does not allocate.
template <class S>
std::span<const formulas::LightAtPoint<S>> lights_at(const SceneS<S>& sc, const Vec3<S>& P,
                                                      std::vector<formulas::LightAtPoint<S>>& scratch) {
  scratch.resize(sc.lights.size());
  for (std::size_t i = 0; i < sc.lights.size(); ++i) {
    const LightS<S>& light = sc.lights[i];
    formulas::LightAtPoint<S>& out = scratch[i];
    if (light.type == model::LightType::directional) {
      out.L = light.toward;
      out.f_att = S(1);
    } else {
      const Vec3<S> to_light = light.position - P;
      out.L = formulas::normalize(to_light);
      out.f_att = formulas::attenuation(light.attenuation, formulas::length(to_light));
    }
    out.Ia = light.Ia;
    out.Id = light.Id;
    out.Is = light.Is;
  }
  return {scratch.data(), scratch.size()};
}

// E + Ka⊗Ia + Σᵢ f_att(dᵢ)·{…}: the direct part of the lighting equation at P, with the
// material's terms at P (textured_terms when it has a texture).
template <class S>
Vec3<S> direct_at(const SceneS<S>& sc, const formulas::MaterialTerms<S>& terms, const Vec3<S>& P,
                  const Vec3<S>& N, const Vec3<S>& V,
                  std::vector<formulas::LightAtPoint<S>>& scratch) {
  return formulas::direct_illumination(terms, sc.Ia_global, N, V, lights_at(sc, P, scratch));
}

// R_v = 2(N·V)N − V, the mirrored view vector.
template <class S>
Vec3<S> reflected_view(const Vec3<S>& N, const Vec3<S>& V) {
  return formulas::reflect(V, N);
}

// T_v: Snell refraction of V entering the surface with η; total internal reflection gives R_v.
template <class S>
Vec3<S> refracted_view(const Vec3<S>& N, const Vec3<S>& V, const S& eta) {
  const formulas::Refraction<S> r = formulas::refract(V, N, eta);
  if (r.total_internal_reflection) return reflected_view(N, V);
  return r.T;
}

// reflect·env(R_v) + refract·env(T_v), the untraced environment terms (each left out when
// its weight is zero).
template <class S>
Vec3<S> environment_terms(const SceneS<S>& sc, const MaterialS<S>& m, const Vec3<S>& N,
                          const Vec3<S>& V) {
  Vec3<S> sum = Vec3<S>::Zero();
  const model::Environment& env = sc.scene->environment;
  if (env.kind == model::EnvironmentKind::none) return sum;
  if (m.has_reflect) sum += m.reflect * formulas::environment(reflected_view(N, V), env);
  if (m.has_refract) sum += m.refract * formulas::environment(refracted_view(N, V, m.ior), env);
  return sum;
}

// The whole lighting equation at P with the environment looked up (no tracing).
template <class S>
Vec3<S> lit_at(const SceneS<S>& sc, const MaterialS<S>& m, const Vec3<S>& P, const Vec3<S>& N,
               const Vec3<S>& V, std::vector<formulas::LightAtPoint<S>>& scratch) {
  bool near_boundary = false;
  Vec3<S> I = direct_at(sc, textured_terms(m.terms, m.texture, P, near_boundary), P, N, V, scratch);
  I += environment_terms(sc, m, N, V);
  return I;
}

// two_sided: when N·V < 0, N ← −N (before anything else uses N).
template <class S>
Vec3<S> two_sided_normal(const SceneS<S>& sc, const Vec3<S>& N, const Vec3<S>& V) {
  if (sc.scene->two_sided && formulas::dot(N, V) < S(0)) return Vec3<S>(-N);
  return N;
}

// The shading normal at vertex k of a triangle: the vertex normal, or the face normal when the
// object's normals are `face`.
template <class S>
const Vec3<S>& corner_normal(const WorldObject<S>& w, const std::array<std::uint32_t, 3>& tri,
                             std::size_t local, int k) {
  return w.normals.empty() ? w.face_normals[local] : w.normals[tri[k]];
}

}  // namespace shadeproof::reference
