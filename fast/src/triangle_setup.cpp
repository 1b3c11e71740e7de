// Triangle set-up in double precision, per the conventions' raster pipeline: view transform,
// near-plane clipping before any division, projection, snapping to 1/256 pixel, guard band,
// culling, zero-area rejection, orientation (A < 0), the top-left flags, and the barycentric
// planes. Coverage is decided later from the snapped integers alone, so it is exact.
// In parallel: per draw, the vertices are projected and snapped once each; then fixed chunks
// of triangles count what they emit, the counts place every chunk in the output, and each
// chunk writes its sub-triangles there in order (ascending primitive id, for any thread
// count). Nothing is allocated per triangle; the output vectors keep their capacity.
#include "clip.hpp"
#include "frame.hpp"
#include "span.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace shadeproof::fast::detail {
namespace {

using model::Vec3;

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

// The frame's triangles (128 bytes each, 64-byte aligned) outgrow the caches many times over
// for a large mesh, and the tile passes read them back in another order: written with
// non-temporal stores, whole cache lines go to memory without first being read from it (half
// the set-up's memory traffic). The ordering is made visible by fence_streaming() before the
// writing task ends. Bits as by plain assignment.
void store_streaming(const Triangle& from, Triangle& to) {
#if defined(__SSE2__)
  static_assert(sizeof(Triangle) % 16 == 0 && alignof(Triangle) % 16 == 0);
  const auto* src = reinterpret_cast<const __m128i*>(&from);
  auto* dst = reinterpret_cast<__m128i*>(&to);
  for (std::size_t k = 0; k < sizeof(Triangle) / 16; ++k)
    _mm_stream_si128(dst + k, _mm_load_si128(src + k));
#else
  to = from;
#endif
}
void fence_streaming() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

// What one chunk of triangles produced: counted in the first pass, written in the second.
struct ChunkOutput {
  std::uint32_t first = 0, count = 0;  // triangles in the draw's range [first, last)
  std::size_t triangles = 0;           // sub-triangles emitted
  std::size_t triangle_offset = 0, attribute_offset = 0;
  Counters counters;
};

class TriangleBuilder {
 public:
  TriangleBuilder(const Frame& f, std::uint32_t draw_index, const ProjectedVertex* projected)
      : f_(f), draw_index_(draw_index), draw_(f.draws[draw_index]), projected_(projected) {}

  // Sets up triangle t. Counting pass (out == nullptr): returns the number of sub-triangles
  // it emits and adds to `counters`. Writing pass: the same sub-triangles written to out[0..),
  // their tile boxes to box[0..) and their attributes from *attr on (advanced).
  int add(std::uint32_t t, Counters& counters, Triangle* out, TileBox* box, float*& attr) const {
    const auto& tri = draw_.object->mesh.triangles[t];
    ++counters.triangles;
    const ProjectedVertex* pv[3] = {&projected_[tri[0]], &projected_[tri[1]], &projected_[tri[2]]};
    if (!(pv[0]->behind || pv[1]->behind || pv[2]->behind)) {
      ClipVertex in[3];
      std::int64_t X[3], Y[3];
      for (int c = 0; c < 3; ++c) {
        if (pv[c]->outside) {  // as in project(): the first vertex outside drops the triangle
          ++counters.dropped;
          return 0;
        }
        in[c] = {pv[c]->x, pv[c]->y, pv[c]->w, {0, 0, 0}, c};
        in[c].beta[c] = 1;
        X[c] = pv[c]->X;
        Y[c] = pv[c]->Y;
      }
      return add_sub_triangle(t, in, X, Y, counters, out, box, attr);
    }
    ClipVertex in[3];
    for (int c = 0; c < 3; ++c) {
      in[c] = {pv[c]->x, pv[c]->y, pv[c]->w, {0, 0, 0}, c};
      in[c].beta[c] = 1;
    }
    ++counters.clipped;
    ClipVertex poly[4];
    const int n = clip_near(in, f_.clip_near, poly);
    // Fan from the first vertex: (v0, v1, v2), (v0, v2, v3).
    int emitted = 0;
    for (int k = 1; k + 1 < n; ++k) {
      const ClipVertex sub[3] = {poly[0], poly[k], poly[k + 1]};
      std::int64_t X[3], Y[3];
      if (!project(sub, X, Y)) {
        ++counters.dropped;
        continue;
      }
      emitted += add_sub_triangle(t, sub, X, Y, counters, out == nullptr ? nullptr : out + emitted,
                                  box == nullptr ? nullptr : box + emitted, attr);
    }
    return emitted;
  }

  // Snapped screen position of a view-space point in front of the near plane:
  // sx = (1 + xv/(w·t·a))·W/2, sy = (1 − yv/(w·t))·H/2. False outside the guard band.
  static bool project_one(const Frame& f, const ClipVertex& v, std::int64_t& X, std::int64_t& Y) {
    const double ta = f.tan_half_fov * f.aspect;
    const double sx = (1 + v.x / (v.w * ta)) * f.width / 2;
    const double sy = (1 - v.y / (v.w * f.tan_half_fov)) * f.height / 2;
    X = snap(sx);
    Y = snap(sy);
    return std::abs(X) < kGuardBand && std::abs(Y) < kGuardBand;  // NaN fails too
  }

 private:
  bool project(const ClipVertex v[3], std::int64_t X[3], std::int64_t Y[3]) const {
    for (int i = 0; i < 3; ++i)
      if (!project_one(f_, v[i], X[i], Y[i])) return false;
    return true;
  }

  int add_sub_triangle(std::uint32_t t, const ClipVertex v[3], const std::int64_t X[3],
                       const std::int64_t Y[3], Counters& counters, Triangle* result,
                       TileBox* box, float*& attr) const {
    const Draw& draw = draw_;
    const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    const model::Cull cull = draw.object->cull;
    if ((cull == model::Cull::back && area > 0) || (cull == model::Cull::front && area < 0)) {
      ++counters.culled;
      return 0;
    }
    if (area == 0) {
      ++counters.zero_area;
      return 0;
    }
    int order[3] = {0, 1, 2};
    if (area > 0) std::swap(order[1], order[2]);  // orient so that A < 0

    std::int32_t oX[3], oY[3];
    for (int i = 0; i < 3; ++i) {
      oX[i] = static_cast<std::int32_t>(X[order[i]]);
      oY[i] = static_cast<std::int32_t>(Y[order[i]]);
    }
    const auto [min_x, max_x] = std::minmax({oX[0], oX[1], oX[2]});
    const auto [min_y, max_y] = std::minmax({oY[0], oY[1], oY[2]});
    const auto x0 = static_cast<std::int32_t>(std::max<std::int64_t>(first_pixel(min_x), 0));
    const auto y0 = static_cast<std::int32_t>(std::max<std::int64_t>(first_pixel(min_y), 0));
    const auto x1 =
        static_cast<std::int32_t>(std::min<std::int64_t>(last_pixel(max_x), f_.width - 1));
    const auto y1 =
        static_cast<std::int32_t>(std::min<std::int64_t>(last_pixel(max_y), f_.height - 1));
    if (x0 > x1 || y0 > y1) return 0;  // no pixel centre inside the box
    if (result == nullptr) return 1;  // counting pass

    // Formed in registers and on the stack, then streamed to the frame (store_streaming).
    Triangle out;
    for (int i = 0; i < 3; ++i) {
      out.X[i] = oX[i];
      out.Y[i] = oY[i];
    }
    out.x0 = x0;
    out.y0 = y0;
    out.x1 = x1;
    out.y1 = y1;
    out.id = draw.first_id + t;
    out.draw = draw_index_;
    // Top-left: (dY == 0 and dX < 0) or dY > 0 for edge e = (i → j).
    out.top_left = 0;
    for (int e = 0; e < 3; ++e) {
      const int i = e, j = (e + 1) % 3;
      const std::int64_t dX = out.X[j] - out.X[i], dY = out.Y[j] - out.Y[i];
      if ((dY == 0 && dX < 0) || dY > 0) out.top_left |= static_cast<std::uint8_t>(1 << e);
    }
    // b_i = E_jk/A (span.hpp); q_i = b_i/w_i.
    const ClipVertex* ov[3] = {&v[order[0]], &v[order[1]], &v[order[2]]};
    for (int i = 0; i < 3; ++i) {
      const Plane b = screen_barycentric(out, i);
      const double w = ov[i]->w;
      out.q[i] = {b.ax / w, b.ay / w, b.c / w};
    }
    out.attr = static_cast<std::uint32_t>(attr - f_.attributes.data());
    attr = write_attributes(t, ov, attr);
    store_streaming(out, *result);
    *box = {static_cast<std::uint32_t>(x0 / kTileSize), static_cast<std::uint32_t>(y0 / kTileSize),
            static_cast<std::uint32_t>(x1 / kTileSize), static_cast<std::uint32_t>(y1 / kTileSize)};
    return 1;
  }

  // Attributes of the sub-triangle's vertices, composed from the original vertices with
  // the clip barycentrics (in double; rounded once).
  // Returns the end of what it wrote from `a` on.
  float* write_attributes(std::uint32_t t, const ClipVertex* const ov[3], float* a) const {
    const Draw& draw = draw_;
    const auto& tri = draw.object->mesh.triangles[t];
    auto vertex_index = [&](int c) { return draw.per_corner ? 3 * t + c : tri[c]; };
    switch (draw.shading) {
      case model::Shading::flat:
        for (float c : draw.vertex_colors[t]) *a++ = c;
        return a;
      case model::Shading::gouraud: {
        const std::array<float, 3>* colour[3];
        bool finite = true;
        for (int c = 0; c < 3; ++c) {
          colour[c] = &draw.vertex_colors[vertex_index(c)];
          for (const float v : *colour[c]) finite = finite && std::isfinite(v);
        }
        for (int i = 0; i < 3; ++i)
          for (int ch = 0; ch < 3; ++ch) {
            // At an original corner β is a unit vector and, all three colours finite, the
            // sum is that corner's colour exactly (1·C exact, 0·C = ±0, and a zero sum is +0,
            // as C + 0 is): the same bits without the products.
            if (finite && ov[i]->corner >= 0) {
              *a++ = (*colour[ov[i]->corner])[ch] + 0.0f;
              continue;
            }
            double sum = 0;
            for (int c = 0; c < 3; ++c) sum += ov[i]->beta[c] * static_cast<double>((*colour[c])[ch]);
            *a++ = static_cast<float>(sum);
          }
        return a;
      }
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
        const float* anchor = a;
        for (int i = 0; i < 3; ++i) {
          const Vec3 p = i == 0 ? sum[0][0] : Vec3(sum[0][i] - sum[0][0]);
          for (int k = 0; k < 3; ++k) *a++ = static_cast<float>(p[k]);
        }
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) *a++ = static_cast<float>(sum[1][i][k]);
        for (int k = 0; k < 3; ++k)  // the anchor's rounding error, P0 − fl(P0)
          *a++ = static_cast<float>(sum[0][0][k] - static_cast<double>(anchor[k]));
        return a;
      }
    }
    return a;
  }

  const Frame& f_;
  std::uint32_t draw_index_;
  const Draw& draw_;
  const ProjectedVertex* projected_;
};

int attributes_per_triangle(const Draw& d) {
  return d.shading == model::Shading::phong     ? kPhongAttributes
         : d.shading == model::Shading::gouraud ? kGouraudAttributes
                                                : kFlatAttributes;
}

constexpr std::uint32_t kChunk = 8192;  // triangles per chunk (the output never depends on it)

// View-space position of every mesh vertex (x = rel·right, y = rel·up, w = rel·forward,
// rel = P − eye), snapped when in front of the near plane: each vertex once, in parallel.
void project_vertices(const Frame& f, const Draw& draw, ProjectedVertex* out) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, draw.positions.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        ProjectedVertex& p = out[v];
                        const Vec3 rel = draw.positions[v] - f.eye;
                        const ClipVertex view = {rel.dot(f.right), rel.dot(f.up),
                                                 rel.dot(f.forward), {0, 0, 0}, -1};
                        p.x = view.x;
                        p.y = view.y;
                        p.w = view.w;
                        p.behind = view.w < f.clip_near;
                        std::int64_t X = 0, Y = 0;
                        p.outside = !p.behind && !TriangleBuilder::project_one(f, view, X, Y);
                        p.X = p.outside ? 0 : static_cast<std::int32_t>(X);
                        p.Y = p.outside ? 0 : static_cast<std::int32_t>(Y);
                      }
                    });
}

}  // namespace

void setup_triangles(Frame& frame) {
  const std::size_t draws = frame.draws.size();
  // Every draw's vertices projected, one after the other.
  std::vector<std::size_t> first_vertex(draws + 1, 0);
  for (std::size_t d = 0; d < draws; ++d)
    first_vertex[d + 1] = first_vertex[d] + frame.draws[d].positions.size();
  frame.projected.resize(first_vertex[draws]);
  for (std::size_t d = 0; d < draws; ++d)
    project_vertices(frame, frame.draws[d], frame.projected.data() + first_vertex[d]);

  // Chunks of each draw's triangles, in draw order.
  struct Chunk {
    std::uint32_t draw;
    ChunkOutput out;
  };
  std::vector<Chunk> chunks;
  for (std::uint32_t d = 0; d < draws; ++d) {
    const auto count = static_cast<std::uint32_t>(frame.draws[d].object->mesh.triangles.size());
    for (std::uint32_t first = 0; first < count; first += kChunk) {
      Chunk c{d, {}};
      c.out.first = first;
      c.out.count = std::min(kChunk, count - first);
      chunks.push_back(c);
    }
  }
  auto builder = [&](std::uint32_t d) {
    return TriangleBuilder(frame, d, frame.projected.data() + first_vertex[d]);
  };
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
    Chunk& c = chunks[i];
    const TriangleBuilder b = builder(c.draw);
    float* no_attributes = nullptr;
    for (std::uint32_t t = c.out.first; t < c.out.first + c.out.count; ++t)
      c.out.triangles +=
          static_cast<std::size_t>(b.add(t, c.out.counters, nullptr, nullptr, no_attributes));
  });
  std::size_t triangles = 0, attributes = 0;
  for (Chunk& c : chunks) {
    c.out.triangle_offset = triangles;
    c.out.attribute_offset = attributes;
    triangles += c.out.triangles;
    attributes += c.out.triangles *
                  static_cast<std::size_t>(attributes_per_triangle(frame.draws[c.draw]));
    Counters& sum = frame.counters;
    sum.triangles += c.out.counters.triangles;
    sum.zero_area += c.out.counters.zero_area;
    sum.culled += c.out.counters.culled;
    sum.clipped += c.out.counters.clipped;
    sum.dropped += c.out.counters.dropped;
  }
  // Resized, not cleared: a frame of the same size as the last constructs nothing, and every
  // element is overwritten below.
  frame.triangles.resize(triangles);
  frame.attributes.resize(attributes);
  frame.tile_box.resize(triangles);
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
    const Chunk& c = chunks[i];
    const TriangleBuilder b = builder(c.draw);
    Counters ignored;
    Triangle* out = frame.triangles.data() + c.out.triangle_offset;
    TileBox* box = frame.tile_box.data() + c.out.triangle_offset;
    float* attr = frame.attributes.data() + c.out.attribute_offset;
    for (std::uint32_t t = c.out.first; t < c.out.first + c.out.count; ++t) {
      const int emitted = b.add(t, ignored, out, box, attr);
      out += emitted;
      box += emitted;
    }
    fence_streaming();
  });
}

}  // namespace shadeproof::fast::detail
