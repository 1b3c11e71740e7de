// The per-vertex transforms of vertex_math.hpp, SIMD over the vertices (one per double lane):
// world positions, the eye-relative vertices with their unit normals, and the view-space
// projection and snapping. Each lane performs the scalar formula's operations in its order
// (no fma: -ffp-contract=off, and none written here), so every target gives the scalar bits;
// the vertices past the last whole vector go through the scalar formulas themselves.
#if defined(SHADEPROOF_FAST_VERTICES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHADEPROOF_FAST_VERTICES_INL_H_
#undef SHADEPROOF_FAST_VERTICES_INL_H_
#else
#define SHADEPROOF_FAST_VERTICES_INL_H_
#endif

#include "frame.hpp"
#include "hwy/highway.h"
#include "kernels-inl.h"
#include "vertex_math.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {

namespace vertices {

using DD = hn::ScalableTag<double>;
using VD = hn::Vec<DD>;

// row_dot: (r₀x + r₁y) + r₂z.
HWY_INLINE VD RowDot(DD d, const double r[3], VD x, VD y, VD z) {
  return hn::Add(hn::Add(hn::Mul(hn::Set(d, r[0]), x), hn::Mul(hn::Set(d, r[1]), y)),
                 hn::Mul(hn::Set(d, r[2]), z));
}

inline constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(double);

}  // namespace vertices

inline void WorldPositions(const detail::AffineRows& a, const model::Vec3* in, std::size_t n,
                           model::Vec3* out) {
  using namespace vertices;
  const DD d;
  const std::size_t N = hn::Lanes(d);
  std::size_t v = 0;
  for (; v + N <= n; v += N) {
    VD x, y, z;
    hn::LoadInterleaved3(d, in[v].data(), x, y, z);
    VD w[3];
    for (int i = 0; i < 3; ++i) w[i] = hn::Add(RowDot(d, a.m[i], x, y, z), hn::Set(d, a.m[i][3]));
    hn::StoreInterleaved3(w[0], w[1], w[2], d, out[v].data());
  }
  for (; v < n; ++v) out[v] = detail::world_position(a, in[v]);
}

inline void WorldVerticesWithNormals(const detail::LinearRows& l, const model::Vec3& eye,
                                     const model::Vec3* positions, const model::Vec3* normals,
                                     std::size_t n, detail::WorldVertex* out) {
  using namespace vertices;
  const DD d;
  const std::size_t N = hn::Lanes(d);
  const VD zero = hn::Zero(d);
  alignas(64) double p[3 * kMaxLanes], u[3 * kMaxLanes];
  std::size_t v = 0;
  for (; v + N <= n; v += N) {
    VD x, y, z;
    hn::LoadInterleaved3(d, positions[v].data(), x, y, z);
    hn::StoreInterleaved3(hn::Sub(x, hn::Set(d, eye.x())), hn::Sub(y, hn::Set(d, eye.y())),
                          hn::Sub(z, hn::Set(d, eye.z())), d, p);
    hn::LoadInterleaved3(d, normals[v].data(), x, y, z);
    VD w[3];
    for (int i = 0; i < 3; ++i) w[i] = RowDot(d, l.m[i], x, y, z);
    const VD sq = hn::Add(hn::Add(hn::Mul(w[0], w[0]), hn::Mul(w[1], w[1])), hn::Mul(w[2], w[2]));
    const auto positive = hn::Gt(sq, zero);  // else the vector as it is (0 or NaN)
    const VD s = hn::Sqrt(sq);
    for (VD& c : w) c = hn::IfThenElse(positive, hn::Div(c, s), c);
    hn::StoreInterleaved3(w[0], w[1], w[2], d, u);
    for (std::size_t k = 0; k < N; ++k) {
      detail::WorldVertex& o = out[v + k];
      std::memcpy(o.p.data(), p + 3 * k, 3 * sizeof(double));
      std::memcpy(o.n.data(), u + 3 * k, 3 * sizeof(double));
    }
  }
  for (; v < n; ++v) out[v] = {positions[v] - eye, detail::unit_normal(l, normals[v])};
}

inline bool ProjectVertices(const detail::Frame& f, const model::Vec3* positions, std::size_t n,
                            detail::ProjectedVertex* out) {
  using namespace vertices;
  const DD d;
  const std::size_t N = hn::Lanes(d);
  const double right[3] = {f.right.x(), f.right.y(), f.right.z()};
  const double up[3] = {f.up.x(), f.up.y(), f.up.z()};
  const double forward[3] = {f.forward.x(), f.forward.y(), f.forward.z()};
  const VD one = hn::Set(d, 1.0), half = hn::Set(d, 0.5), scale = hn::Set(d, 256.0);
  const VD two = hn::Set(d, 2.0), band = hn::Set(d, detail::kGuardBand);
  const VD ta = hn::Set(d, f.tan_half_fov * f.aspect), t = hn::Set(d, f.tan_half_fov);
  const VD width = hn::Set(d, static_cast<double>(f.width));
  const VD height = hn::Set(d, static_cast<double>(f.height));
  const VD clip = hn::Set(d, f.clip_near);
  alignas(64) double view[3][kMaxLanes], snapped[2][kMaxLanes];
  bool any_behind = false;
  std::size_t v = 0;
  for (; v + N <= n; v += N) {
    VD x, y, z;
    hn::LoadInterleaved3(d, positions[v].data(), x, y, z);
    x = hn::Sub(x, hn::Set(d, f.eye.x()));
    y = hn::Sub(y, hn::Set(d, f.eye.y()));
    z = hn::Sub(z, hn::Set(d, f.eye.z()));
    const VD vx = RowDot(d, right, x, y, z), vy = RowDot(d, up, x, y, z),
             vw = RowDot(d, forward, x, y, z);
    // snap_view_point: ((1 ± x/(w·t…))·W)/2, then ⌊256·s + ½⌋.
    const VD sx = hn::Div(hn::Mul(hn::Add(one, hn::Div(vx, hn::Mul(vw, ta))), width), two);
    const VD sy = hn::Div(hn::Mul(hn::Sub(one, hn::Div(vy, hn::Mul(vw, t))), height), two);
    const VD fx = hn::Floor(hn::Add(hn::Mul(scale, sx), half));
    const VD fy = hn::Floor(hn::Add(hn::Mul(scale, sy), half));
    const auto behind = hn::Lt(vw, clip);
    const auto inside = hn::And(hn::Lt(hn::Abs(fx), band), hn::Lt(hn::Abs(fy), band));
    hn::Store(vx, d, view[0]);
    hn::Store(vy, d, view[1]);
    hn::Store(vw, d, view[2]);
    hn::Store(fx, d, snapped[0]);
    hn::Store(fy, d, snapped[1]);
    const std::uint32_t behind_bits = MaskBits(d, behind), inside_bits = MaskBits(d, inside);
    for (std::size_t k = 0; k < N; ++k) {
      detail::ProjectedVertex& p = out[v + k];
      p.x = view[0][k];
      p.y = view[1][k];
      p.w = view[2][k];
      p.behind = (behind_bits >> k) & 1;
      const bool in = (inside_bits >> k) & 1;
      p.outside = !p.behind && !in;
      const bool snapped_here = !p.behind && in;
      p.X = snapped_here ? static_cast<std::int32_t>(snapped[0][k]) : 0;
      p.Y = snapped_here ? static_cast<std::int32_t>(snapped[1][k]) : 0;
      any_behind = any_behind || p.behind;
    }
  }
  for (; v < n; ++v) {
    out[v] = detail::project_vertex(f, positions[v]);
    any_behind = any_behind || out[v].behind;
  }
  return any_behind;
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
