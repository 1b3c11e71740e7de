// Face, vertex and sphere normals (lecture: "Face Normal", "Vertex Normal", "Normal to
// Sphere").
#pragma once

#include "shadeproof/formulas/vectors.hpp"

#include <span>

namespace shadeproof::formulas {

// n = (p1 − p0) × (p2 − p0): the triangle's normal before normalisation, |n| = twice its
// area; its direction is the counter-clockwise one (right-hand rule over p0 → p1 → p2).
template <class S>
Vec3<S> face_normal_unnormalized(const Vec3<S>& p0, const Vec3<S>& p1, const Vec3<S>& p2) {
  return cross(Vec3<S>(p1 - p0), Vec3<S>(p2 - p0));
}

// n = (p1 − p0) × (p2 − p0) / |(p1 − p0) × (p2 − p0)|, so that n · (p − p0) = 0 on the plane.
// A degenerate (zero-area) triangle gives NaN components; the rasterizers cull those first.
template <class S>
Vec3<S> face_normal(const Vec3<S>& p0, const Vec3<S>& p1, const Vec3<S>& p2) {
  return normalize(face_normal_unnormalized(p0, p1, p2));
}

// n = (n_1 + n_2 + … + n_k) / |n_1 + n_2 + … + n_k| over the faces sharing the vertex (unit
// face normals for the lecture's average; unnormalised ones weight by area), summed in the
// order given. No faces, or normals that cancel, give NaN components.
// Call as vertex_normal<S>(normals): a span parameter does not deduce S.
template <class S>
Vec3<S> vertex_normal(std::span<const Vec3<S>> face_normals) {
  Vec3<S> sum(S(0), S(0), S(0));
  for (const Vec3<S>& n : face_normals) sum = Vec3<S>(sum + n);
  return normalize(sum);
}

// The unit sphere f(p) = p · p − 1 = 0 has n = [∂f/∂x, ∂f/∂y, ∂f/∂z]ᵀ = p (the lecture drops
// the factor 2 of ∇f = 2p). Unit only when p is on the sphere; returned exactly as given.
template <class S>
Vec3<S> sphere_normal(const Vec3<S>& p) {
  return p;
}

// The sphere |p − c| = r: n = (p − c)/r, unit when p is on it. r = 0 gives ±inf/NaN.
template <class S>
Vec3<S> sphere_normal(const Vec3<S>& p, const Vec3<S>& center, const S& radius) {
  return Vec3<S>((p.x() - center.x()) / radius, (p.y() - center.y()) / radius,
                 (p.z() - center.z()) / radius);
}

}  // namespace shadeproof::formulas
