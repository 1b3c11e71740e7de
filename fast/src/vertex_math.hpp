// The per-vertex transforms in double, each written as one fixed sequence of IEEE operations
// (no fma: the fast path is compiled with -ffp-contract=off), so that the SIMD versions over
// vertices (vertices-inl.h, one per target) give the same bits: a vertex is transformed the
// same by every target, by the scalar path, and by the clipper's re-projection.
#pragma once

#include "frame.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace shadeproof::fast::detail {

// Rows of a matrix applied to a column vector: r·v = (r₀x + r₁y) + r₂z, summed in that order
// (Eigen's for a 3-vector's dot product).
inline double row_dot(const double r[3], double x, double y, double z) {
  return (r[0] * x + r[1] * y) + r[2] * z;
}

// An affine object → world transform's top 3×4 (its last row is 0 0 0 1), and the 3×3 that
// maps normals (the inverse transpose of its upper 3×3).
struct AffineRows {
  double m[3][4];
};
struct LinearRows {
  double m[3][3];
};
inline AffineRows affine_rows(const model::Mat4& t) {
  AffineRows a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) a.m[i][j] = t(i, j);
  return a;
}
inline LinearRows linear_rows(const Eigen::Matrix3d& m) {
  LinearRows l;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l.m[i][j] = m(i, j);
  return l;
}

// World position M·(p, 1): (r·p) + t per row.
inline model::Vec3 world_position(const AffineRows& a, const model::Vec3& p) {
  model::Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = row_dot(a.m[i], p.x(), p.y(), p.z()) + a.m[i][3];
  return out;
}

// The unit normal of L·n: v/√|v|² with |v|² = (v₀² + v₁²) + v₂², where |v|² > 0; v itself
// otherwise (0, or NaN: as Eigen's normalized()).
inline model::Vec3 unit_normal(const LinearRows& l, const model::Vec3& n) {
  model::Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = row_dot(l.m[i], n.x(), n.y(), n.z());
  const double z = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
  if (!(z > 0)) return v;
  const double s = std::sqrt(z);
  return {v[0] / s, v[1] / s, v[2] / s};
}

// Snapping to the guard band: |floor(256·s + ½)| < 2²⁴ (1/256 pixel); NaN is outside.
inline constexpr double kGuardBand = 16777216.0;  // 2²⁴

// The snapped screen position of a view-space point (x, y, w) in front of the near plane:
// sx = (1 + x/(w·t·a))·W/2, sy = (1 − y/(w·t))·H/2 (t = tan(fov/2), a the aspect), then
// X = ⌊256·sx + ½⌋, Y likewise, in 1/256 pixel. False outside the guard band (X, Y unset).
inline bool snap_view_point(const Frame& f, double x, double y, double w, std::int64_t& X,
                            std::int64_t& Y) {
  const double ta = f.tan_half_fov * f.aspect;
  const double sx = (1 + x / (w * ta)) * f.width / 2;
  const double sy = (1 - y / (w * f.tan_half_fov)) * f.height / 2;
  const double fx = std::floor(256.0 * sx + 0.5), fy = std::floor(256.0 * sy + 0.5);
  if (!(std::abs(fx) < kGuardBand && std::abs(fy) < kGuardBand)) return false;
  X = static_cast<std::int64_t>(fx);
  Y = static_cast<std::int64_t>(fy);
  return true;
}

// A world position as the triangle set-up sees it: view space x = rel·right, y = rel·up,
// w = rel·forward (rel = P − eye), behind when w < the clipping plane, else snapped
// (snap_view_point) or outside the guard band.
inline ProjectedVertex project_vertex(const Frame& f, const model::Vec3& position) {
  const double rx = position.x() - f.eye.x(), ry = position.y() - f.eye.y(),
               rz = position.z() - f.eye.z();
  const double right[3] = {f.right.x(), f.right.y(), f.right.z()};
  const double up[3] = {f.up.x(), f.up.y(), f.up.z()};
  const double forward[3] = {f.forward.x(), f.forward.y(), f.forward.z()};
  ProjectedVertex p;
  p.x = row_dot(right, rx, ry, rz);
  p.y = row_dot(up, rx, ry, rz);
  p.w = row_dot(forward, rx, ry, rz);
  p.behind = p.w < f.clip_near;
  std::int64_t X = 0, Y = 0;
  p.outside = !p.behind && !snap_view_point(f, p.x, p.y, p.w, X, Y);
  p.X = p.outside ? 0 : static_cast<std::int32_t>(X);
  p.Y = p.outside ? 0 : static_cast<std::int32_t>(Y);
  return p;
}

// The SIMD versions (vertices-inl.h, one per target; render.cc's Backend): the same bits as
// the functions above, for n vertices.
struct VertexKernels {
  // out[v] = world_position(a, in[v]).
  void (*world_positions)(const AffineRows& a, const model::Vec3* in, std::size_t n,
                          model::Vec3* out);
  // out[v] = {positions[v] − eye, unit_normal(l, normals[v])}.
  void (*world_vertices)(const LinearRows& l, const model::Vec3& eye,
                         const model::Vec3* positions, const model::Vec3* normals, std::size_t n,
                         WorldVertex* out);
  // out[v] = project_vertex(f, positions[v]); returns whether any is behind.
  bool (*project)(const Frame& f, const model::Vec3* positions, std::size_t n,
                  ProjectedVertex* out);
};

}  // namespace shadeproof::fast::detail
