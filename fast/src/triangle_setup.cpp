// Triangle set-up in double precision, per the conventions' raster pipeline: view transform,
// near-plane clipping before any division, projection, snapping to 1/256 pixel, guard band,
// culling, zero-area rejection, orientation (A < 0), the top-left flags, and the barycentric
// planes. Coverage is decided later from the snapped integers alone, so it is exact.
#include "frame.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace shadeproof::fast::detail {
namespace {

using model::Vec3;

// A polygon vertex: view-space position (x, y, w = depth) and its barycentric coordinates
// with respect to the original triangle.
struct ClipVertex {
  double x, y, w;
  double beta[3];
};

// Sutherland–Hodgman against w ≥ near. A vertex on edge (a, b) is a + s·(b − a),
// s = (near − w_a)/(w_b − w_a); it keeps the original triangle's barycentrics.
int clip_near(const ClipVertex in[3], double near_plane, ClipVertex out[4]) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % 3];
    const bool a_in = a.w >= near_plane, b_in = b.w >= near_plane;
    if (a_in) out[n++] = a;
    if (a_in != b_in) {
      const double s = (near_plane - a.w) / (b.w - a.w);
      ClipVertex& v = out[n++];
      v.x = a.x + s * (b.x - a.x);
      v.y = a.y + s * (b.y - a.y);
      v.w = near_plane;
      for (int k = 0; k < 3; ++k) v.beta[k] = a.beta[k] + s * (b.beta[k] - a.beta[k]);
    }
  }
  return n;
}

constexpr std::int64_t kGuardBand = std::int64_t{1} << 24;

// Snapping: X = floor(256·sx + ½), in 1/256 pixel.
std::int64_t snap(double s) { return static_cast<std::int64_t>(std::floor(256.0 * s + 0.5)); }

// Pixels whose centre 256·x + 128 lies in [lo, hi] (snapped units): x in [first, last].
std::int64_t first_pixel(std::int64_t lo) {
  const std::int64_t t = lo - 128;  // ceil(t / 256)
  return t >= 0 ? (t + 255) / 256 : -((-t) / 256);
}
std::int64_t last_pixel(std::int64_t hi) {
  const std::int64_t t = hi - 128;  // floor(t / 256)
  return t >= 0 ? t / 256 : -((-t + 255) / 256);
}

class TriangleBuilder {
 public:
  explicit TriangleBuilder(Frame& f) : f_(f) {}

  void add(std::uint32_t draw_index, std::uint32_t t) {
    const Draw& draw = f_.draws[draw_index];
    const auto& tri = draw.object->mesh.triangles[t];
    ++f_.counters.triangles;
    ClipVertex in[3];
    bool needs_clip = false;
    for (int c = 0; c < 3; ++c) {
      const Vec3 rel = draw.positions[tri[c]] - f_.eye;
      in[c] = {rel.dot(f_.right), rel.dot(f_.up), rel.dot(f_.forward), {0, 0, 0}};
      in[c].beta[c] = 1;
      needs_clip = needs_clip || in[c].w < f_.clip_near;
    }
    ClipVertex poly[4];
    int n = 3;
    if (needs_clip) {
      ++f_.counters.clipped;
      n = clip_near(in, f_.clip_near, poly);
    } else {
      std::copy(in, in + 3, poly);
    }
    // Fan from the first vertex: (v0, v1, v2), (v0, v2, v3).
    for (int k = 1; k + 1 < n; ++k) {
      const ClipVertex sub[3] = {poly[0], poly[k], poly[k + 1]};
      add_sub_triangle(draw_index, t, sub);
    }
  }

 private:
  void add_sub_triangle(std::uint32_t draw_index, std::uint32_t t, const ClipVertex v[3]) {
    const Draw& draw = f_.draws[draw_index];
    const double ta = f_.tan_half_fov * f_.aspect;
    std::int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
      // sx = (1 + xv/(w·t·a))·W/2, sy = (1 − yv/(w·t))·H/2
      const double sx = (1 + v[i].x / (v[i].w * ta)) * f_.width / 2;
      const double sy = (1 - v[i].y / (v[i].w * f_.tan_half_fov)) * f_.height / 2;
      X[i] = snap(sx);
      Y[i] = snap(sy);
      if (!(std::abs(X[i]) < kGuardBand && std::abs(Y[i]) < kGuardBand)) {
        ++f_.counters.dropped;  // also catches NaN: a snapped NaN fails the test
        return;
      }
    }
    const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    const model::Cull cull = draw.object->cull;
    if ((cull == model::Cull::back && area > 0) || (cull == model::Cull::front && area < 0)) {
      ++f_.counters.culled;
      return;
    }
    if (area == 0) {
      ++f_.counters.zero_area;
      return;
    }
    int order[3] = {0, 1, 2};
    if (area > 0) std::swap(order[1], order[2]);  // orient so that A < 0

    Triangle out{};
    for (int i = 0; i < 3; ++i) {
      out.X[i] = static_cast<std::int32_t>(X[order[i]]);
      out.Y[i] = static_cast<std::int32_t>(Y[order[i]]);
    }
    const auto [min_x, max_x] = std::minmax({out.X[0], out.X[1], out.X[2]});
    const auto [min_y, max_y] = std::minmax({out.Y[0], out.Y[1], out.Y[2]});
    out.x0 = static_cast<std::int32_t>(std::max<std::int64_t>(first_pixel(min_x), 0));
    out.y0 = static_cast<std::int32_t>(std::max<std::int64_t>(first_pixel(min_y), 0));
    out.x1 = static_cast<std::int32_t>(std::min<std::int64_t>(last_pixel(max_x), f_.width - 1));
    out.y1 = static_cast<std::int32_t>(std::min<std::int64_t>(last_pixel(max_y), f_.height - 1));
    if (out.x0 > out.x1 || out.y0 > out.y1) return;  // no pixel centre inside the box
    out.id = draw.first_id + t;
    out.draw = draw_index;

    // Edge e = (i → j), E_ij(P) = (Xj − Xi)(Py − Yi) − (Yj − Yi)(Px − Xi) with
    // P = (256x + 128, 256y + 128): E = −256·dY·x + 256·dX·y + dX(128 − Yi) − dY(128 − Xi).
    // Top-left: (dY == 0 and dX < 0) or dY > 0.
    Plane edge[3];
    for (int e = 0; e < 3; ++e) {
      const int i = e, j = (e + 1) % 3;
      const std::int64_t dX = out.X[j] - out.X[i], dY = out.Y[j] - out.Y[i];
      if ((dY == 0 && dX < 0) || dY > 0) out.top_left |= static_cast<std::uint8_t>(1 << e);
      edge[e].ax = static_cast<double>(-256 * dY);
      edge[e].ay = static_cast<double>(256 * dX);
      edge[e].c = static_cast<double>(dX * (128 - out.Y[i]) - dY * (128 - out.X[i]));
    }
    // b0 = E_12/A, b1 = E_20/A, b2 = E_01/A; q_i = b_i/w_i.
    const double a = static_cast<double>(-std::abs(area));
    const ClipVertex* ov[3] = {&v[order[0]], &v[order[1]], &v[order[2]]};
    for (int i = 0; i < 3; ++i) {
      const Plane& e = edge[(i + 1) % 3];
      out.b[i] = {e.ax / a, e.ay / a, e.c / a};
      const double w = ov[i]->w;
      out.q[i] = {out.b[i].ax / w, out.b[i].ay / w, out.b[i].c / w};
      out.q_sum.ax += out.q[i].ax;
      out.q_sum.ay += out.q[i].ay;
      out.q_sum.c += out.q[i].c;
    }
    out.attr = static_cast<std::uint32_t>(f_.attributes.size());
    push_attributes(draw, t, ov);
    f_.triangles.push_back(out);
  }

  // Attributes of the sub-triangle's vertices, composed from the original vertices with
  // the clip barycentrics (in double; rounded once).
  void push_attributes(const Draw& draw, std::uint32_t t, const ClipVertex* const ov[3]) {
    auto& a = f_.attributes;
    const auto& tri = draw.object->mesh.triangles[t];
    auto vertex_index = [&](int c) { return draw.per_corner ? 3 * t + c : tri[c]; };
    switch (draw.shading) {
      case model::Shading::flat:
        for (float c : draw.vertex_colors[t]) a.push_back(c);
        return;
      case model::Shading::gouraud:
        for (int i = 0; i < 3; ++i)
          for (int ch = 0; ch < 3; ++ch) {
            double sum = 0;
            for (int c = 0; c < 3; ++c)
              sum += ov[i]->beta[c] * static_cast<double>(draw.vertex_colors[vertex_index(c)][ch]);
            a.push_back(static_cast<float>(sum));
          }
        return;
      case model::Shading::phong: {
        // Positions as the anchor P0 and the edges P1 − P0, P2 − P0 (in double, rounded
        // once): the kernel then forms S − P = (S − P0) − (b1·e1 + b2·e2) from small numbers
        // instead of cancelling S against a rounded P near a light or the eye.
        Vec3 sum[2][3];
        for (int what = 0; what < 2; ++what)
          for (int i = 0; i < 3; ++i) {
            sum[what][i] = Vec3::Zero();
            for (int c = 0; c < 3; ++c) {
              const WorldVertex& wv = draw.vertices[vertex_index(c)];
              sum[what][i] += ov[i]->beta[c] * (what == 0 ? wv.p : wv.n);
            }
          }
        const std::size_t anchor = a.size();
        for (int i = 0; i < 3; ++i) {
          const Vec3 p = i == 0 ? sum[0][0] : Vec3(sum[0][i] - sum[0][0]);
          for (int k = 0; k < 3; ++k) a.push_back(static_cast<float>(p[k]));
        }
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) a.push_back(static_cast<float>(sum[1][i][k]));
        for (int k = 0; k < 3; ++k)  // the anchor's rounding error, P0 − fl(P0)
          a.push_back(static_cast<float>(sum[0][0][k] - static_cast<double>(a[anchor + k])));
        return;
      }
    }
  }

  Frame& f_;
};

}  // namespace

void setup_triangles(Frame& frame) {
  frame.triangles.clear();
  frame.attributes.clear();
  // Reserve for the unclipped case: growing these by doubling costs page faults and copies
  // that dominate the set-up of a million-triangle frame.
  std::size_t triangles = 0, attributes = 0;
  for (const Draw& d : frame.draws) {
    const std::size_t n = d.object->mesh.triangles.size();
    triangles += n;
    attributes += n * (d.shading == model::Shading::phong     ? kPhongAttributes
                       : d.shading == model::Shading::gouraud ? kGouraudAttributes
                                                              : kFlatAttributes);
  }
  frame.triangles.reserve(triangles);
  frame.attributes.reserve(attributes);
  TriangleBuilder builder(frame);
  for (std::uint32_t d = 0; d < frame.draws.size(); ++d) {
    const auto count = frame.draws[d].object->mesh.triangles.size();
    for (std::uint32_t t = 0; t < count; ++t) builder.add(d, t);
  }
}

}  // namespace shadeproof::fast::detail
