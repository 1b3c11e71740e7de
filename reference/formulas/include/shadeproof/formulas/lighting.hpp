// The Phong reflection model's terms (lecture: "Ambient Lighting", "Diffuse Lighting",
// "Specular Lighting", "Halfway Vector [Blinn]"). Colours are Vec3 (linear RGB); K_x are
// material colours M_x, I_x light colours L_x, combined by ⊗.
#pragma once

#include "shadeproof/formulas/vectors.hpp"

#include <algorithm>

namespace shadeproof::formulas {

// x^n with 0^0 = 1 (shininess 0 gives a specular factor of 1 wherever it is evaluated).
// x ≥ 0, n ≥ 0; pow as the platform gives it (powf for float: the naive baseline).
template <class S>
S power(const S& x, const S& n) {
  using std::pow;
  return n == S(0) ? S(1) : S(pow(x, n));
}

// Ambient reflection K_a I_a = L_a ⊗ M_a.
template <class S>
Vec3<S> ambient(const Vec3<S>& Ka, const Vec3<S>& Ia) {
  return hadamard(Ka, Ia);
}

// Lambert's cosine law f(θ) = max(cos θ, 0) = max(N · L, 0). NaN in, NaN out.
template <class S>
S lambert(const Vec3<S>& N, const Vec3<S>& L) {
  using std::max;
  return max(dot(N, L), S(0));
}

// Diffuse reflection max(L · N, 0)·(L_d ⊗ M_d).
template <class S>
Vec3<S> diffuse(const Vec3<S>& Kd, const Vec3<S>& Id, const Vec3<S>& N, const Vec3<S>& L) {
  return scale(lambert(N, L), hadamard(Id, Kd));
}

// Phong's specular factor (max(V · R, 0))^n, R = 2(N · L)N − L. The caller makes it 0 when
// N · L ≤ 0. Float32: a relative error of u in V · R becomes ≈ n·u in the result.
template <class S>
S phong_specular(const Vec3<S>& R, const Vec3<S>& V, const S& n) {
  using std::max;
  return power(max(dot(V, R), S(0)), n);
}

// Blinn's halfway vector H = (L + V)/|L + V|. L = −V gives NaN (0/0).
template <class S>
Vec3<S> blinn_halfway(const Vec3<S>& L, const Vec3<S>& V) {
  return normalize(Vec3<S>(L.x() + V.x(), L.y() + V.y(), L.z() + V.z()));
}

// Blinn's specular factor (max(N · H, 0))^n (K_s I_s (N · H)^n'); 0 by the caller when
// N · L ≤ 0.
template <class S>
S blinn_specular(const Vec3<S>& N, const Vec3<S>& H, const S& n) {
  using std::max;
  return power(max(dot(N, H), S(0)), n);
}

// Specular reflection factor·(L_s ⊗ M_s), factor = Phong's or Blinn's.
template <class S>
Vec3<S> specular(const Vec3<S>& Ks, const Vec3<S>& Is, const S& factor) {
  return scale(factor, hadamard(Is, Ks));
}

// The same with a factor per channel (Cook–Torrance, whose Fresnel term depends on F0_λ).
template <class S>
Vec3<S> specular(const Vec3<S>& Ks, const Vec3<S>& Is, const Vec3<S>& factor) {
  return hadamard(factor, hadamard(Is, Ks));
}

}  // namespace shadeproof::formulas
