// Triangle set-up in double precision, per the conventions' raster pipeline: view transform,
// near-plane clipping before any division, projection, snapping to 1/256 pixel, guard band,
// culling, zero-area rejection, orientation (A < 0), the top-left flags, and the barycentric
// planes. Coverage is decided later from the snapped integers alone, so it is exact.
// In parallel: per draw, the vertices are projected and snapped once each; then fixed chunks
// of triangles, each owning a fixed range of output slots (one per triangle, two for a
// triangle with a vertex behind the near plane, as a clipped triangle can become two), write
// their sub-triangles there in order (ascending primitive id, for any thread count), in one
// pass.
// Slots a chunk leaves unused are gaps with an empty tile box: binning lists them in no tile,
// so nothing reads them. Nothing is allocated per triangle; the output vectors keep their
// capacity.
// A chunk goes through its triangles in batches of kSetupBatch, set up by the frame's target
// SIMD across the triangles (setup-inl.h) up to their records' words; this file writes the
// records, boxes and attributes of the lanes that produce a triangle, and sets up the lanes
// with a vertex behind the near plane one by one (TriangleBuilder::add), in lane order. Both
// give the same bits (tests/fast/setup_test.cpp).
#include "clip.hpp"
#include "frame.hpp"
#include "span.hpp"
#include "vertex_math.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace shadeproof::fast::detail {
namespace {

using model::Vec3;

// Pixels whose centre 256·x + 128 lies in [lo, hi] (snapped units): x in [first, last].
std::int64_t first_pixel(std::int64_t lo) {
  const std::int64_t t = lo - 128;  // ceil(t / 256)
  return t >= 0 ? (t + 255) / 256 : -((-t) / 256);
}
std::int64_t last_pixel(std::int64_t hi) {
  const std::int64_t t = hi - 128;  // floor(t / 256)
  return t >= 0 ? t / 256 : -((-t + 255) / 256);
}

// What a set-up triangle is made of before its perspective weights: the oriented snapped
// corners, the covered pixel box, the ids and the top-left flags (frame.hpp's Triangle).
struct TriangleFields {
  std::int64_t X[3], Y[3];
  std::int64_t x0, y0, x1, y1;
  std::int64_t id, draw, attr, top_left;
};

// Two 32-bit fields as one little-endian word: lo's and hi's low 32 bits.
std::uint64_t word_of(std::int64_t lo, std::int64_t hi) {
  return (static_cast<std::uint64_t>(lo) & 0xffffffffu) | (static_cast<std::uint64_t>(hi) << 32);
}

// The frame's triangles (128 bytes each, 64-byte aligned) outgrow the caches many times over
// for a large mesh, and the tile passes read them back in another order: written with
// non-temporal stores, whole cache lines go to memory without first being read from it (half
// the set-up's memory traffic). The ordering is made visible by fence_streaming() before the
// writing task ends. A triangle is its 16 words in order (word(k) for k = 0..15: the nine
// perspective weights' bits, then the integer fields two to a word, as laid out in Triangle).
template <class Word>
void stream_triangle(const Word& word, Triangle& to) {
  static_assert(offsetof(Triangle, q) == 0 && offsetof(Triangle, X) == 72 &&
                offsetof(Triangle, Y) == 84 && offsetof(Triangle, x0) == 96 &&
                offsetof(Triangle, id) == 112 && offsetof(Triangle, draw) == 116 &&
                offsetof(Triangle, attr) == 120 && offsetof(Triangle, top_left) == 124);
#if defined(__SSE2__)
  auto* dst = reinterpret_cast<__m128i*>(&to);
  for (int i = 0; i < 8; ++i)
    _mm_stream_si128(dst + i, _mm_set_epi64x(static_cast<std::int64_t>(word(2 * i + 1)),
                                             static_cast<std::int64_t>(word(2 * i))));
#else
  for (int k = 0; k < 16; ++k) {
    const std::uint64_t w = word(k);
    std::memcpy(reinterpret_cast<char*>(&to) + 8 * k, &w, 8);
  }
#endif
}

// The scalar path's triangle (the clipped ones, and every triangle without a batch): the
// perspective weights q_i = b_i/w_i with b_i = E_jk/A (span.hpp's screen_barycentric), `area`
// the oriented corners' doubled area A (< 0, exact); the padding is zero.
void store_triangle(const TriangleFields& t, std::int64_t area, const double w[3], Triangle& to) {
  std::uint64_t word[16];
  const auto a = static_cast<double>(area);
  for (int i = 0; i < 3; ++i) {  // b_i = E_jk/A: plane i is edge i + 1 (span.hpp's edge_plane)
    const Plane E = edge_plane(t.X, t.Y, i == 2 ? 0 : i + 1);
    word[3 * i] = std::bit_cast<std::uint64_t>(E.ax / a / w[i]);
    word[3 * i + 1] = std::bit_cast<std::uint64_t>(E.ay / a / w[i]);
    word[3 * i + 2] = std::bit_cast<std::uint64_t>(E.c / a / w[i]);
  }
  word[9] = word_of(t.X[0], t.X[1]);
  word[10] = word_of(t.X[2], t.Y[0]);
  word[11] = word_of(t.Y[1], t.Y[2]);
  word[12] = word_of(t.x0, t.y0);
  word[13] = word_of(t.x1, t.y1);
  word[14] = word_of(t.id, t.draw);
  word[15] = word_of(t.attr, t.top_left);
  stream_triangle([&](int k) { return word[k]; }, to);
}
void fence_streaming() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

// A chunk of one draw's triangles, its output slots and what it counted.
struct Chunk {
  std::uint32_t draw = 0;
  std::uint32_t first = 0, count = 0;  // triangles in the draw's range [first, first + count)
  std::size_t slot = 0, slots = 0;     // its output slots [slot, slot + slots)
  std::size_t attribute_offset = 0;
  Counters counters;
};

// The tile box of a gap: rows 1 to 0, no tile.
constexpr TileBox kNoTiles = {0, 1, 0, 0};

class TriangleBuilder {
 public:
  TriangleBuilder(const Frame& f, std::uint32_t draw_index, const ProjectedVertex* projected)
      : f_(f), draw_index_(draw_index), draw_(f.draws[draw_index]), projected_(projected) {}

  // Whether triangle t has a vertex behind the near plane: the triangles clipped (into up to
  // two sub-triangles), the others set up whole (at most one).
  static bool clipped(const std::array<std::uint32_t, 3>& tri, const ProjectedVertex* projected) {
    return projected[tri[0]].behind || projected[tri[1]].behind || projected[tri[2]].behind;
  }

  // Sets up triangle t: its sub-triangles (0, 1, or 2 when clipped) written to out[0..),
  // their tile boxes to box[0..) and their attributes from *attr on (advanced); returns how
  // many, and adds to `counters`.
  int add(std::uint32_t t, Counters& counters, Triangle* out, TileBox* box, float*& attr) const {
    const auto& tri = draw_.object->mesh.triangles[t];
    ++counters.triangles;
    const ProjectedVertex* pv[3] = {&projected_[tri[0]], &projected_[tri[1]], &projected_[tri[2]]};
    if (!clipped(tri, projected_)) {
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
      emitted += add_sub_triangle(t, sub, X, Y, counters, out + emitted, box + emitted, attr);
    }
    return emitted;
  }

  // Lane `lane` of a set-up batch, triangle t (not clipped, and producing a triangle): its
  // triangle written to *out, its tile box to *box and its attributes from *attr on
  // (advanced), as add() would have.
  void add_from_batch(std::uint32_t t, const SetupBatch& b, int lane, Triangle* out,
                      TileBox* box, float*& attr) const {
    const auto offset = static_cast<std::int64_t>(attr - f_.attributes.data());
    const std::uint64_t last = b.word[15][lane] | word_of(offset, 0);
    stream_triangle([&](int k) { return k == 15 ? last : b.word[k][lane]; }, *out);
    std::memcpy(box->data(), &b.box[0][lane], 8);
    std::memcpy(box->data() + 2, &b.box[1][lane], 8);
    static constexpr double kUnit[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const bool swapped = (b.swapped >> lane) & 1u;
    const int order[3] = {0, swapped ? 2 : 1, swapped ? 1 : 2};
    const Corner corners[3] = {{kUnit[order[0]], order[0]}, {kUnit[order[1]], order[1]},
                               {kUnit[order[2]], order[2]}};
    attr = write_attributes(t, corners, attr);
  }

 private:
  // The snapped screen positions of three view-space points in front of the near plane
  // (vertex_math.hpp): false when one is outside the guard band.
  bool project(const ClipVertex v[3], std::int64_t X[3], std::int64_t Y[3]) const {
    for (int i = 0; i < 3; ++i)
      if (!snap_view_point(f_, v[i].x, v[i].y, v[i].w, X[i], Y[i])) return false;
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

    TriangleFields out;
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
      if ((dY == 0 && dX < 0) || dY > 0) out.top_left |= 1 << e;
    }
    const ClipVertex* ov[3] = {&v[order[0]], &v[order[1]], &v[order[2]]};
    const double w[3] = {ov[0]->w, ov[1]->w, ov[2]->w};
    out.attr = attr - f_.attributes.data();
    const Corner corners[3] = {{ov[0]->beta, ov[0]->corner}, {ov[1]->beta, ov[1]->corner},
                               {ov[2]->beta, ov[2]->corner}};
    attr = write_attributes(t, corners, attr);
    store_triangle(out, area > 0 ? -area : area, w, *result);
    *box = {static_cast<std::uint32_t>(x0 / kTileSize), static_cast<std::uint32_t>(y0 / kTileSize),
            static_cast<std::uint32_t>(x1 / kTileSize), static_cast<std::uint32_t>(y1 / kTileSize)};
    return 1;
  }

  // A sub-triangle's vertex as its attributes are composed: its barycentrics with respect to
  // the original triangle, and the original corner it is (−1 for a vertex made by clipping).
  struct Corner {
    const double* beta;
    int corner;
  };

  // Attributes of the sub-triangle's vertices, composed from the original vertices with
  // the clip barycentrics (in double; rounded once).
  // Returns the end of what it wrote from `a` on.
  float* write_attributes(std::uint32_t t, const Corner ov[3], float* a) const {
    const Draw& draw = draw_;
    const auto& tri = draw.object->mesh.triangles[t];
    auto vertex_index = [&](int c) { return draw.per_corner ? 3 * t + c : tri[c]; };
    switch (draw.shading) {
      case model::Shading::flat:
        for (float c : draw.vertex_colors[t]) *a++ = c;
        return a;
      case model::Shading::gouraud: {
        const std::array<float, 3>* colour[3];
        bool finite = draw.colours_finite;  // else this triangle's three are checked
        for (int c = 0; c < 3; ++c) colour[c] = &draw.vertex_colors[vertex_index(c)];
        if (!finite) {
          finite = true;
          for (int c = 0; c < 3; ++c)
            for (const float v : *colour[c]) finite = finite && std::isfinite(v);
        }
        for (int i = 0; i < 3; ++i)
          for (int ch = 0; ch < 3; ++ch) {
            // At an original corner β is a unit vector and, all three colours finite, the
            // sum is that corner's colour exactly (1·C exact, 0·C = ±0, and a zero sum is +0,
            // as C + 0 is): the same bits without the products.
            if (finite && ov[i].corner >= 0) {
              *a++ = (*colour[ov[i].corner])[ch] + 0.0f;
              continue;
            }
            double sum = 0;
            for (int c = 0; c < 3; ++c) sum += ov[i].beta[c] * static_cast<double>((*colour[c])[ch]);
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
              sum[what][i] += ov[i].beta[c] * (what == 0 ? wv.p : wv.n);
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

constexpr std::uint32_t kChunk = 2048;  // triangles per chunk (the output never depends on it)

// View-space position of every mesh vertex (vertex_math.hpp's project_vertex), each vertex
// once, in parallel: by the target's SIMD kernel over each block, or one by one when there
// is none (the same bits). Returns whether any vertex is behind the near plane.
bool project_vertices(const Frame& f, const Draw& draw, const VertexKernels* kernels,
                      ProjectedVertex* out) {
  std::atomic<bool> any_behind{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, draw.positions.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      bool behind = false;
                      if (kernels != nullptr) {
                        behind = kernels->project(f, draw.positions.data() + r.begin(),
                                                  r.size(), out + r.begin());
                      } else {
                        for (std::size_t v = r.begin(); v != r.end(); ++v) {
                          out[v] = project_vertex(f, draw.positions[v]);
                          behind = behind || out[v].behind;
                        }
                      }
                      if (behind) any_behind.store(true, std::memory_order_relaxed);
                    });
  return any_behind.load();
}

}  // namespace

void setup_triangles(Frame& frame, SetUpBatchFn batch, const VertexKernels* vertices) {
  const std::size_t draws = frame.draws.size();
  // Every draw's vertices projected, one after the other.
  std::vector<std::size_t> first_vertex(draws + 1, 0);
  for (std::size_t d = 0; d < draws; ++d)
    first_vertex[d + 1] = first_vertex[d] + frame.draws[d].positions.size();
  frame.projected.resize(first_vertex[draws]);
  // Chunks of each draw's triangles, in draw order, and their slots: one per triangle, and a
  // second for each triangle with a vertex behind the near plane (counted per chunk, only in
  // a draw that has such a vertex).
  std::vector<Chunk> chunks;
  std::vector<bool> clips(draws);
  for (std::uint32_t d = 0; d < draws; ++d) {
    clips[d] = project_vertices(frame, frame.draws[d], vertices,
                                frame.projected.data() + first_vertex[d]);
    const auto count = static_cast<std::uint32_t>(frame.draws[d].object->mesh.triangles.size());
    for (std::uint32_t first = 0; first < count; first += kChunk) {
      Chunk c;
      c.draw = d;
      c.first = first;
      c.count = std::min(kChunk, count - first);
      c.slots = c.count;
      chunks.push_back(c);
    }
  }
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
    Chunk& c = chunks[i];
    if (!clips[c.draw]) return;
    const auto& mesh = frame.draws[c.draw].object->mesh;
    const ProjectedVertex* pv = frame.projected.data() + first_vertex[c.draw];
    for (std::uint32_t t = c.first; t < c.first + c.count; ++t)
      if (TriangleBuilder::clipped(mesh.triangles[t], pv)) ++c.slots;
  });
  std::size_t slots = 0, attributes = 0;
  for (Chunk& c : chunks) {
    c.slot = slots;
    c.attribute_offset = attributes;
    slots += c.slots;
    attributes += c.slots * static_cast<std::size_t>(attributes_per_triangle(frame.draws[c.draw]));
  }
  // Resized, not cleared: a frame of the same size as the last constructs nothing, and every
  // slot is written below (a triangle or a gap).
  frame.triangles.resize(slots);
  frame.attributes.resize(attributes);
  frame.tile_box.resize(slots);
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t i) {
    Chunk& c = chunks[i];
    const ProjectedVertex* pv = frame.projected.data() + first_vertex[c.draw];
    const TriangleBuilder b(frame, c.draw, pv);
    Triangle* out = frame.triangles.data() + c.slot;
    TileBox* box = frame.tile_box.data() + c.slot;
    float* attr = frame.attributes.data() + c.attribute_offset;
    const std::uint32_t end = c.first + c.count;
    if (batch == nullptr) {
      for (std::uint32_t t = c.first; t < end; ++t) {
        const int emitted = b.add(t, c.counters, out, box, attr);
        out += emitted;
        box += emitted;
      }
    } else {
      SetupBatch lanes;
      for (std::uint32_t t = c.first; t < end; t += kSetupBatch) {
        const int n = static_cast<int>(std::min<std::uint32_t>(kSetupBatch, end - t));
        batch(frame, c.draw, pv, t, n, lanes);
        // The clipped lanes are counted by add().
        c.counters.triangles += static_cast<std::uint64_t>(n - std::popcount(lanes.clipped));
        c.counters.culled += lanes.culled;
        c.counters.zero_area += lanes.zero_area;
        c.counters.dropped += lanes.dropped;
        // In lane order: the clipped triangles by the scalar path, the others from the lanes.
        for (std::uint32_t todo = lanes.clipped | lanes.emitted; todo != 0; todo &= todo - 1) {
          const int k = std::countr_zero(todo);
          const std::uint32_t tk = t + static_cast<std::uint32_t>(k);
          if ((lanes.clipped >> k) & 1u) {
            const int emitted = b.add(tk, c.counters, out, box, attr);
            out += emitted;
            box += emitted;
          } else {
            b.add_from_batch(tk, lanes, k, out, box, attr);
            ++out;
            ++box;
          }
        }
      }
    }
    std::fill(box, frame.tile_box.data() + c.slot + c.slots, kNoTiles);
    c.counters.set_up = static_cast<std::uint64_t>(out - (frame.triangles.data() + c.slot));
    fence_streaming();
  });
  Counters& sum = frame.counters;
  for (const Chunk& c : chunks) {
    sum.triangles += c.counters.triangles;
    sum.zero_area += c.counters.zero_area;
    sum.culled += c.counters.culled;
    sum.clipped += c.counters.clipped;
    sum.dropped += c.counters.dropped;
    sum.set_up += c.counters.set_up;
  }
}

}  // namespace shadeproof::fast::detail
