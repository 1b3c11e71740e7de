// Interpolation across a triangle (lecture: "Gouraud Shading", "Phong Shading"). The value
// type T is a scalar S or a colour/vector Vec3<S>; positions and weights are S.
#pragma once

#include "shadeproof/formulas/vectors.hpp"

#include <array>

namespace shadeproof::formulas {

// The lecture's edge 1–2 at scanline y_s: I_a = I_1 − (I_1 − I_2)(y_1 − y_s)/(y_1 − y_2).
// Exactly I_1 at y_s = y_1; I_2 at y_s = y_2 up to the rounding of I_1 − (I_1 − I_2).
// y_1 = y_2 (a horizontal edge) gives 0/0.
template <class T, class S>
T gouraud_scanline_a(const T& I1, const T& I2, const S& y1, const S& y2, const S& ys) {
  const S t = (y1 - ys) / (y1 - y2);
  return T(I1 - T(I1 - I2) * t);
}

// The lecture's edge 1–3: I_b = I_1 − (I_1 − I_3)(y_1 − y_s)/(y_1 − y_3).
template <class T, class S>
T gouraud_scanline_b(const T& I1, const T& I3, const S& y1, const S& y3, const S& ys) {
  const S t = (y1 - ys) / (y1 - y3);
  return T(I1 - T(I1 - I3) * t);
}

// Along the scanline from x_a to x_b: I_p = I_b − (I_b − I_a)(x_b − x_p)/(x_b − x_a).
// Exactly I_b at x_p = x_b; x_a = x_b gives 0/0.
template <class T, class S>
T gouraud_scanline_p(const T& Ia, const T& Ib, const S& xa, const S& xb, const S& xp) {
  const S t = (xb - xp) / (xb - xa);
  return T(Ib - T(Ib - Ia) * t);
}

// The affine (screen-space linear) value Σ b_i a_i, b the barycentric weights (Σ b_i = 1),
// summed in vertex order. Equal to the scanline I_p in exact arithmetic.
template <class T, class S>
T barycentric_affine(const S& b0, const S& b1, const S& b2, const T& a0, const T& a1,
                     const T& a2) {
  return T(T(a0 * b0) + T(a1 * b1) + T(a2 * b2));
}

// Perspective-correct weights b_i' = (b_i/w_i) / Σ_j (b_j/w_j), w_i > 0 the vertex depths.
// Equal depths give back b (up to rounding).
template <class S>
std::array<S, 3> perspective_weights(const S& b0, const S& b1, const S& b2, const S& w0,
                                     const S& w1, const S& w2) {
  const S q0 = b0 / w0, q1 = b1 / w1, q2 = b2 / w2;
  const S sum = q0 + q1 + q2;
  return {q0 / sum, q1 / sum, q2 / sum};
}

// Phong shading's per-pixel normal: the interpolated vertex normals, renormalised,
// n = normalize(Σ b_i n_i).
template <class S>
Vec3<S> phong_normal(const S& b0, const S& b1, const S& b2, const Vec3<S>& n0,
                     const Vec3<S>& n1, const Vec3<S>& n2) {
  return normalize(barycentric_affine(b0, b1, b2, n0, n1, n2));
}

// (1 − t)·a + t·b: exactly a at t = 0 and exactly b at t = 1 (for finite a, b), unlike
// a + t(b − a).
template <class T, class S>
T lerp(const T& a, const T& b, const S& t) {
  return T(T(a * (S(1) - t)) + T(b * t));
}

}  // namespace shadeproof::formulas
