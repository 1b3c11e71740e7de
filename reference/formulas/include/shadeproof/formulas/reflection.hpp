// Reflection and refraction vectors (lecture: "Angle of Reflection", "Indices of
// Refraction"). L is the unit vector from the surface point toward the light (or the viewer,
// for the mirrored view vector), N the unit normal on L's side.
#pragma once

#include "shadeproof/formulas/vectors.hpp"

namespace shadeproof::formulas {

// R = 2(L · N)N − L: L mirrored about N, θ_r = θ_i, |R| = |L| for unit N. Float32: a few ulp
// per component; nothing special at L · N ≤ 0 (R then points below the surface).
template <class S>
Vec3<S> reflect(const Vec3<S>& L, const Vec3<S>& N) {
  const S two_LoN = S(2) * dot(L, N);
  return Vec3<S>(two_LoN * N.x() - L.x(), two_LoN * N.y() - L.y(), two_LoN * N.z() - L.z());
}

// The lecture's derivation of R: with the projection (N · L)N of L onto N,
//   S = (N · L)N − L,   R = (N · L)N + S.
// Equal to reflect() in exact arithmetic; in floating point it rounds differently.
template <class S>
Vec3<S> reflect_via_s(const Vec3<S>& L, const Vec3<S>& N) {
  const S NoL = dot(N, L);
  const Vec3<S> projection = scale(NoL, N);
  const Vec3<S> s(projection.x() - L.x(), projection.y() - L.y(), projection.z() - L.z());
  return Vec3<S>(projection.x() + s.x(), projection.y() + s.y(), projection.z() + s.z());
}

template <class S>
struct Refraction {
  bool total_internal_reflection = false;
  S cos_theta_t = S(0);
  Vec3<S> T = Vec3<S>(S(0), S(0), S(0));
};

// Snell's law, sin θ_i / sin θ_t = η_t/η_i = η, for L arriving on the side N points to
// (cos θ_i = N · L ≥ 0, L and N unit, η > 0):
//   cos θ_t = √(1 − (1/η²)(1 − cos² θ_i)),
//   T = −(1/η)L − (cos θ_t − (1/η) cos θ_i)N   (unit, on the other side of the surface).
// Total internal reflection exactly when the radicand is negative: then T = 0 and
// cos θ_t = 0. A radicand of exactly 0 is grazing transmission (cos θ_t = 0, T ⟂ N).
// NaN inputs give a NaN radicand, which is not negative: NaN T, no TIR. Near the TIR
// boundary the problem itself is ill-conditioned (d cos θ_t / d radicand → ∞).
template <class S>
Refraction<S> refract(const Vec3<S>& L, const Vec3<S>& N, const S& eta) {
  using std::sqrt;
  const S cos_theta_i = dot(N, L);
  const S inv_eta = S(1) / eta;
  const S radicand = S(1) - (S(1) / (eta * eta)) * (S(1) - cos_theta_i * cos_theta_i);
  Refraction<S> r;
  if (radicand < S(0)) {
    r.total_internal_reflection = true;
    return r;
  }
  r.cos_theta_t = sqrt(radicand);
  const S n_coefficient = r.cos_theta_t - inv_eta * cos_theta_i;
  r.T = Vec3<S>(-inv_eta * L.x() - n_coefficient * N.x(), -inv_eta * L.y() - n_coefficient * N.y(),
                -inv_eta * L.z() - n_coefficient * N.z());
  return r;
}

}  // namespace shadeproof::formulas
