// Triangle set-up for raster visibility (docs/conventions.md, "Raster visibility", steps 1–6):
// view transform, near clipping, projection, snapping, guard band, culling, zero area and
// orientation. Its output is a list of screen sub-triangles in primitive-id order.
#pragma once

#include "camera.hpp"
#include "edges.hpp"
#include "scene_s.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace shadeproof::reference {

// A vertex of the clipped polygon: view-space position and the barycentric coordinates of the
// original triangle that locate it (unit vectors for original vertices).
template <class S>
struct ClipVertex {
  Vec3<S> view;
  Vec3<S> bary;
};

template <class S>
struct ClippedPolygon {
  std::array<ClipVertex<S>, 4> v;
  int count = 0;
};

// Sutherland–Hodgman against w = −z ≥ near, in view space before any division. Edges are
// walked v0→v1, v1→v2, v2→v0; a vertex inside is kept, and an edge crossing the plane adds
// a + s·(b − a), s = (near − w_a)/(w_b − w_a), with a its inside and b its outside end (so a
// shared edge clips to the same point in both its triangles). Barycentrics compose the same way.
template <class S>
ClippedPolygon<S> clip_near(const std::array<ClipVertex<S>, 3>& tri, const S& near_plane) {
  ClippedPolygon<S> out;
  auto depth = [](const ClipVertex<S>& v) { return S(-v.view[2]); };
  for (int i = 0; i < 3; ++i) {
    const ClipVertex<S>& cur = tri[i];
    const ClipVertex<S>& next = tri[(i + 1) % 3];
    const bool cur_in = depth(cur) >= near_plane;
    const bool next_in = depth(next) >= near_plane;
    if (cur_in) out.v[out.count++] = cur;
    if (cur_in != next_in) {
      const ClipVertex<S>& a = cur_in ? cur : next;
      const ClipVertex<S>& b = cur_in ? next : cur;
      const S s = (near_plane - depth(a)) / (depth(b) - depth(a));
      out.v[out.count++] = {Vec3<S>(a.view + s * (b.view - a.view)),
                            Vec3<S>(a.bary + s * (b.bary - a.bary))};
    }
  }
  return out;
}

// A screen sub-triangle ready to rasterize, oriented so that its signed area A < 0.
template <class S>
struct ScreenTriangle {
  std::array<SnappedVertex, 3> v;
  std::array<S, 3> w;           // unsnapped depth of each vertex
  std::array<Vec3<S>, 3> bary;  // original-triangle barycentrics of each vertex
  std::int64_t area = 0;        // A' = E_12 + E_20 + E_01 (< 0)
  std::uint32_t id = 0;         // primitive id of the original triangle
  std::uint32_t object = 0;
  std::uint32_t local = 0;      // triangle index within its object's mesh
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // pixel bounds, inclusive, clamped to the image
};

struct SetupCounts {
  std::uint64_t triangles = 0, zero_area = 0, culled = 0, clipped = 0, dropped = 0;
  void add(const SetupCounts& o) {
    triangles += o.triangles;
    zero_area += o.zero_area;
    culled += o.culled;
    clipped += o.clipped;
    dropped += o.dropped;
  }
};

// Step 4: X = floor(256·sx + ½) as a 64-bit integer; false when outside the guard band
// (|X| ≥ 2²⁴) or not finite, checked in S before any conversion.
template <class S>
bool snap(const S& s, std::int64_t& out) {
  using std::floor;
  const S scaled = floor(S(kSubpixel) * s + S(0.5));
  if (!(scaled > S(-kGuardBand) && scaled < S(kGuardBand))) return false;
  out = static_cast<std::int64_t>(static_cast<double>(scaled));  // |scaled| < 2²⁴: exact
  return true;
}

// The first and last pixel whose centre 256p + 128 lies in [lo, hi], clamped to [0, n − 1].
inline void pixel_span(std::int64_t lo, std::int64_t hi, int n, int& first, int& last) {
  auto floor_div = [](std::int64_t a, std::int64_t b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
  };
  const std::int64_t f = -floor_div(-(lo - kSubpixel / 2), kSubpixel);  // ceil
  const std::int64_t l = floor_div(hi - kSubpixel / 2, kSubpixel);
  first = static_cast<int>(f < 0 ? 0 : f);
  last = static_cast<int>(l > n - 1 ? n - 1 : l);
}

// Steps 1–6 for one triangle, appending its sub-triangles to `out`. Counts, per original
// triangle: clipped (crossing the near plane), dropped (entirely behind it, or a clipped
// vertex outside the guard band: the whole triangle is dropped), culled (its sub-triangles of
// non-zero area culled), zero area (every sub-triangle of zero snapped area).
template <class S>
void setup_triangle(const SceneS<S>& sc, std::size_t object, std::size_t local,
                    std::vector<ScreenTriangle<S>>& out, SetupCounts& counts) {
  const model::Object& obj = sc.scene->objects[object];
  const WorldObject<S>& w = sc.objects[object];
  const CameraS<S>& cam = sc.camera;
  const auto& tri = obj.mesh.triangles[local];
  ++counts.triangles;

  // 1. Transform (world positions are precomputed) to view space.
  std::array<ClipVertex<S>, 3> in;
  for (int k = 0; k < 3; ++k) {
    in[k].view = to_view(cam, w.positions[tri[k]]);
    in[k].bary = Vec3<S>::Unit(k);
  }
  // 3. Clip against the near plane.
  const ClippedPolygon<S> poly = clip_near(in, cam.near_plane);
  if (poly.count < 3) {
    ++counts.dropped;
    return;
  }
  if (poly.count != 3 || !(poly.v[0].view == in[0].view && poly.v[1].view == in[1].view &&
                           poly.v[2].view == in[2].view))
    ++counts.clipped;

  // 4. Project and snap every polygon vertex; the guard band drops the whole triangle.
  std::array<SnappedVertex, 4> snapped;
  std::array<S, 4> depth;
  for (int k = 0; k < poly.count; ++k) {
    depth[k] = -poly.v[k].view[2];
    if (!snap(screen_x(cam, poly.v[k].view[0], depth[k]), snapped[k].X) ||
        !snap(screen_y(cam, poly.v[k].view[1], depth[k]), snapped[k].Y)) {
      ++counts.dropped;
      return;
    }
  }

  // Fan from the first vertex: (v0, v1, v2), (v0, v2, v3).
  bool any_culled = false, any_kept = false;
  for (int f = 0; f + 2 < poly.count; ++f) {
    std::array<int, 3> k{0, f + 1, f + 2};
    const std::int64_t A = signed_area(snapped[k[0]], snapped[k[1]], snapped[k[2]]);
    if (A == 0) continue;  // 5. zero area: nothing is divided by it
    // 2. Cull by the sign of the snapped area: back drops A > 0, front drops A < 0.
    if ((obj.cull == model::Cull::back && A > 0) || (obj.cull == model::Cull::front && A < 0)) {
      any_culled = true;
      continue;
    }
    // 6. Orient so that A < 0: swap v1 and v2 with their attributes.
    if (A > 0) std::swap(k[1], k[2]);
    ScreenTriangle<S> t;
    for (int i = 0; i < 3; ++i) {
      t.v[i] = snapped[k[i]];
      t.w[i] = depth[k[i]];
      t.bary[i] = poly.v[k[i]].bary;
    }
    const EdgeValues e = EdgeSetup(t.v).at(t.v[0]);  // A' is the same at any point
    t.area = e.e[0] + e.e[1] + e.e[2];
    t.id = sc.first_id[object] + static_cast<std::uint32_t>(local);
    t.object = static_cast<std::uint32_t>(object);
    t.local = static_cast<std::uint32_t>(local);
    const auto [xmin, xmax] = std::minmax({t.v[0].X, t.v[1].X, t.v[2].X});
    const auto [ymin, ymax] = std::minmax({t.v[0].Y, t.v[1].Y, t.v[2].Y});
    pixel_span(xmin, xmax, cam.width_px, t.x0, t.x1);
    pixel_span(ymin, ymax, cam.height_px, t.y0, t.y1);
    any_kept = true;
    if (t.x0 <= t.x1 && t.y0 <= t.y1) out.push_back(std::move(t));
  }
  if (!any_kept) {
    if (any_culled)
      ++counts.culled;
    else
      ++counts.zero_area;
  }
}

}  // namespace shadeproof::reference
