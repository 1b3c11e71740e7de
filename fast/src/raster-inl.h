// Rasterization of one tile in two passes over its bin (triangles in ascending id):
//   1. visibility: exact integer row spans (span.hpp), kept for pass 2, then per vector of
//      pixels the depth w = 1/Σ(b_i/w_i), the near/far test and the depth test (strictly
//      nearer wins, so on equal depth the earlier, lower id stays);
//   2. shading: only the pixels a triangle won; flat and Gouraud colours are interpolated
//      here, Phong points are queued in SoA and shaded by whole vectors.
#if defined(SHADEPROOF_FAST_RASTER_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHADEPROOF_FAST_RASTER_INL_H_
#undef SHADEPROOF_FAST_RASTER_INL_H_
#else
#define SHADEPROOF_FAST_RASTER_INL_H_
#endif

#include "hwy/cache_control.h"
#include "shade-inl.h"
#include "span.hpp"
#include "tile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {

using detail::kTileSize;
using detail::Plane;
using detail::TileScratch;
using detail::Triangle;

// f(x + k, y) for the lanes k = 0, 1, …, evaluated as f(x0, y) + ax·(x + k − x0) with x0
// the first pixel of the row's span: f(x0, y) in double (the plane's constant may be large,
// cancelling against ax·x + ay·y), rounded once; then one float multiply and one add, never
// fused. At x0 the pixel is inside the triangle, so no term is much larger than the values
// the plane takes there (a barycentric in [0, 1]). The result depends only on the pixel and
// the span, not on the vector width, so every target computes the same depth bit for bit
// (coverage must not depend on the target). PlaneRow holds the row's part (f(x0, y) rounded,
// and ax), formed once per row span; the lanes' offsets x + k − x0 are exact small integers
// in float, so stepping them by N from the iota gives the same values as forming them at
// each vector.
template <class D>
struct PlaneRow {
  VF<D> ax, base;
};
template <class D>
HWY_INLINE PlaneRow<D> PlaneRowAt(D d, const Plane& plane, int y, int x0) {
  const double base = plane.c + plane.ax * x0 + plane.ay * y;
  return {hn::Set(d, static_cast<float>(plane.ax)), hn::Set(d, static_cast<float>(base))};
}
template <class D>
HWY_INLINE VF<D> PlaneAt(const PlaneRow<D>& row, VF<D> offset) {
  return hn::Add(hn::Mul(row.ax, offset), row.base);
}

// The tile's pixel rectangle [x0, x1] × [y0, y1] and its buffers.
struct TileRect {
  int x0, y0, x1, y1;
  std::size_t local(int x, int y) const {
    return static_cast<std::size_t>(y - y0) * kTileSize + static_cast<std::size_t>(x - x0);
  }
};

// Calls body(x, dx, in_span_mask) for every vector of pixels x, x + 1, … of the row span
// [lo, hi], dx holding x + k − lo in lane k (PlaneAt's offsets).
template <class D, class Body>
HWY_INLINE void ForEachVectorOfSpan(D d, const detail::SpanRow& row, Body&& body) {
  const int N = static_cast<int>(hn::Lanes(d));
  const VF<D> step = hn::Set(d, static_cast<float>(N));
  VF<D> dx = hn::Iota(d, 0.0f);
  for (int x = row.lo; x <= row.hi; x += N, dx = hn::Add(dx, step))
    body(x, dx, hn::FirstN(d, static_cast<std::size_t>(row.hi - x + 1)));
}

// The row spans of a triangle whose pixels in the tile [xa, xb] × [ya, yb] fit one vector
// per row and whose snapped extents W, H (max − min of its corners' X and Y) are below 2¹⁴
// (64 pixels): the edge functions E(x) = K − 256·dY·x of row_edge at every lane of every
// row, one row past the box included, are below (H + 256)·W + (W + 256·N)·H < 2³¹ in
// magnitude, so they are evaluated exactly in int32 lanes — per lane −256·dY, per row +256·dX
// — and the inside test E ≤ t is row_span's: the same spans, without its per-edge branches.
// A convex triangle covers one run of each row, so the span is the first true lane and the
// count of true lanes. emit(y, lo, hi, inside) also gets the row's inside mask (lane k:
// pixel xa + k; int32 lanes, as many as the float vectors'). False when the triangle is not
// so narrow (nothing emitted).
template <class Emit>
HWY_INLINE bool NarrowRowSpans(const Triangle& tri, int ya, int yb, int xa, int xb, Emit&& emit) {
  const hn::ScalableTag<std::int32_t> di;
  constexpr std::int32_t kLimit = std::int32_t{1} << 14;
  const auto [min_x, max_x] = std::minmax({tri.X[0], tri.X[1], tri.X[2]});
  const auto [min_y, max_y] = std::minmax({tri.Y[0], tri.Y[1], tri.Y[2]});
  if (xb - xa >= static_cast<int>(hn::Lanes(di)) || max_x - min_x >= kLimit ||
      max_y - min_y >= kLimit)
    return false;
  const std::int64_t py = 256 * static_cast<std::int64_t>(ya) + 128;
  const auto iota = hn::Iota(di, 0);
  hn::Vec<decltype(di)> E[3], row_step[3], bound[3];
  for (int e = 0; e < 3; ++e) {
    const auto [dX, dY, t, K] = detail::row_edge(tri, e, py);
    E[e] = hn::Add(hn::Set(di, static_cast<std::int32_t>(K - 256 * dY * xa)),
                   hn::Mul(iota, hn::Set(di, static_cast<std::int32_t>(-256 * dY))));
    row_step[e] = hn::Set(di, static_cast<std::int32_t>(256 * dX));
    bound[e] = hn::Set(di, static_cast<std::int32_t>(t + 1));  // E ≤ t ⇔ E < t + 1
  }
  const auto in_box = hn::FirstN(di, static_cast<std::size_t>(xb - xa + 1));
  for (int y = ya; y <= yb; ++y) {
    const auto inside =
        hn::And(in_box, hn::And(hn::Lt(E[0], bound[0]),
                                hn::And(hn::Lt(E[1], bound[1]), hn::Lt(E[2], bound[2]))));
    if (!hn::AllFalse(di, inside)) {
      const int lo = xa + static_cast<int>(hn::FindKnownFirstTrue(di, inside));
      emit(y, lo, lo + static_cast<int>(hn::CountTrue(di, inside)) - 1, inside);
    }
    for (int e = 0; e < 3; ++e) E[e] = hn::Add(E[e], row_step[e]);
  }
  return true;
}

// The pixels of `tri` in the tile: rows [ya, yb] × columns [xa, xb].
struct TileCrop {
  int ya, yb, xa, xb;
};
inline TileCrop CropToTile(const Triangle& tri, const TileRect& r) {
  return {std::max(tri.y0, r.y0), std::min(tri.y1, r.y1), std::max(tri.x0, r.x0),
          std::min(tri.x1, r.x1)};
}

// The row spans of `tri` in the tile by span.hpp (for a triangle wider than NarrowRowSpans
// takes): RowSpans from kWalkedRows rows on, whose set-up costs what row_span's divisions on
// two rows do, else row_span per row; each appended to the scratch's span list and passed to
// body(span).
inline constexpr int kWalkedRows = 4;
template <class Body>
HWY_INLINE void ForEachWideRowSpan(const Triangle& tri, const TileCrop& c, TileScratch& s,
                                   Body&& body) {
  auto emit = [&](int y, int lo, int hi) {
    s.spans.push_back({y, lo, hi});
    body(s.spans.back());
  };
  int lo, hi;
  if (c.yb - c.ya >= kWalkedRows) {  // many rows: the bounds carried from row to row
    detail::RowSpans rows(tri, c.ya, c.xa, c.xb);
    for (int y = c.ya; y <= c.yb; ++y)
      if (rows.next(lo, hi)) emit(y, lo, hi);
    return;
  }
  for (int y = c.ya; y <= c.yb; ++y)
    if (detail::row_span(tri, y, c.xa, c.xb, lo, hi)) emit(y, lo, hi);
}

// Writes every channel of rows [ya, yb] of the tile r from its buffers b: colour where
// covered, the background elsewhere (so an image can be reused from frame to frame,
// render_into). The image is planar like the tile's buffers, so each row goes out as whole
// vectors per channel; the depth buffer is already +inf wherever no triangle won
// (VisibilityPass writes depth and id together).
// Where a row of the image starts on a whole vector (its channels are cache-line aligned,
// model::Channel, so every row when the width is a multiple of the lanes), its whole vectors
// are streamed (non-temporal stores: the 24 bytes a pixel of the frame are not read back, so
// they need not be fetched into the cache first); the caller fences (FlushStream) before the
// image is read.
inline void StoreRows(const detail::Frame& f, const TileRect& r, const detail::TileBuffers& b,
                      int ya, int yb, model::Image& image, detail::TileCounts& counts) {
  using D = hn::ScalableTag<float>;
  const D d;
  const hn::RebindToUnsigned<D> du;
  const int N = static_cast<int>(hn::Lanes(d));
  const VF<D> background[3] = {hn::Set(d, f.background[0]), hn::Set(d, f.background[1]),
                               hn::Set(d, f.background[2])};
  const VF<D> one = hn::Set(d, 1.0f), zero = hn::Zero(d);
  float* out_rgb[3] = {image.r.data(), image.g.data(), image.b.data()};
  const int width = r.x1 - r.x0 + 1;
  std::size_t covered = 0, nonfinite = 0;
  for (int y = ya; y <= yb; ++y) {
    const std::size_t row = r.local(r.x0, y), out_row = image.index(r.x0, y);
    const bool streamed = out_row % static_cast<std::size_t>(N) == 0;  // whole vectors aligned
    for (int x = 0; x < width; x += N) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      const std::size_t o = out_row + static_cast<std::size_t>(x);
      const auto id = hn::LoadU(du, b.id + i);
      const auto hit = hn::RebindMask(d, hn::Ne(id, hn::Zero(du)));
      VF<D> rgb[3];
      for (int c = 0; c < 3; ++c) rgb[c] = hn::IfThenElse(hit, hn::LoadU(d, b.rgb[c] + i), background[c]);
      const VF<D> depth = hn::LoadU(d, b.depth + i);
      const VF<D> coverage = hn::IfThenElse(hit, one, zero);
      const auto finite =
          hn::And(hn::IsFinite(rgb[0]), hn::And(hn::IsFinite(rgb[1]), hn::IsFinite(rgb[2])));
      if (x + N <= width) {
        auto put = [streamed](auto v, auto tag, auto* to) {
          if (streamed) hn::Stream(v, tag, to);
          else hn::StoreU(v, tag, to);
        };
        for (int c = 0; c < 3; ++c) put(rgb[c], d, out_rgb[c] + o);
        put(coverage, d, image.coverage.data() + o);
        put(id, du, image.id.data() + o);
        put(depth, d, image.depth.data() + o);
        covered += hn::CountTrue(d, hit);
        nonfinite += hn::CountTrue(d, hn::AndNot(finite, hit));
      } else {  // the row's last, partial vector
        const auto tail = hn::FirstN(d, static_cast<std::size_t>(width - x));
        for (int c = 0; c < 3; ++c) hn::BlendedStore(rgb[c], tail, d, out_rgb[c] + o);
        hn::BlendedStore(coverage, tail, d, image.coverage.data() + o);
        hn::BlendedStore(id, hn::RebindMask(du, tail), du, image.id.data() + o);
        hn::BlendedStore(depth, tail, d, image.depth.data() + o);
        covered += hn::CountTrue(d, hn::And(hit, tail));
        nonfinite += hn::CountTrue(d, hn::And(hn::AndNot(finite, hit), tail));
      }
    }
  }
  counts.covered += covered;
  counts.nonfinite += nonfinite;
}

// The tile the scratch's current buffers hold, whole.
inline void StoreTile(const detail::Frame& f, const TileRect& r, const TileScratch& s,
                      model::Image& image, detail::TileCounts& counts) {
  StoreRows(f, r, *s.tile, r.y0, r.y1, image, counts);
}

// The pending tile's next `rows` rows (or as many as are left), then none is pending if none
// is left.
inline void StorePendingRows(const detail::Frame& f, TileScratch& s, int rows) {
  detail::PendingStore& p = s.pending;
  if (p.from == nullptr) return;
  const int end = std::min(p.y1 + 1, p.next + rows);
  StoreRows(f, TileRect{p.x0, p.y0, p.x1, p.y1}, *p.from, p.next, end - 1, *p.image, p.counts);
  p.next = end;
  if (end > p.y1) p.from = nullptr;
}
inline void StorePendingTile(const detail::Frame& f, TileScratch& s) {
  StorePendingRows(f, s, kTileSize);
}

// Spreads the pending tile's rows over the next tile's n bin entries, visited twice (the
// visibility and the shading pass): `rows_per` rows every `step` entries, an integer
// countdown per entry (StoreRowsDue), whatever is left stored after the passes.
inline void SchedulePendingRows(TileScratch& s, std::size_t n) {
  detail::PendingStore& p = s.pending;
  if (p.from == nullptr || n == 0) return;  // no entries: all stored after the passes
  const std::size_t rows = static_cast<std::size_t>(p.y1 - p.y0 + 1), visits = 2 * n;
  p.step = visits >= rows ? static_cast<int>(visits / rows) : 1;
  p.rows_per = visits >= rows ? 1 : static_cast<int>((rows + visits - 1) / visits);
  p.countdown = p.step;
}
inline void StoreRowsDue(const detail::Frame& f, TileScratch& s) {
  detail::PendingStore& p = s.pending;
  if (p.from == nullptr || --p.countdown > 0) return;
  p.countdown = p.step;
  StorePendingRows(f, s, p.rows_per);
}

// Asks for the set-up record (two cache lines) of the bin's triangle `ahead` entries on,
// and, for the shading pass, its attributes: a bin of a large mesh lists triangles from
// all over the record array, each read once per pass.
inline constexpr std::size_t kPrefetchAhead = 8;
inline void PrefetchEntry(const detail::Frame& f, const detail::Frame::Bin& bin, std::size_t j,
                          bool attributes) {
  if (j + kPrefetchAhead >= bin.size()) return;
  const Triangle& t = f.triangles[bin.first[j + kPrefetchAhead]];
  hwy::Prefetch(&t);
  hwy::Prefetch(reinterpret_cast<const char*>(&t) + 64);
  if (attributes) hwy::Prefetch(f.attributes.data() + t.attr);
}

// Pass 1 over a tile's bin: per triangle its row spans (kept for pass 2), then per vector
// of a span's pixels w = 1/Σ b_i/w_i, correctly rounded (in both modes: coverage must not
// depend on it), the near/far test and the depth test. PlaneAt's offsets are x − lo for the
// span's first pixel lo wherever the vector starts, so a pixel's depth has the same bits
// for the narrow triangles (one vector per row, from the crop's first column, under the
// row's inside mask) as for the others (vectors from lo on).
inline void VisibilityPass(const detail::Frame& f, const detail::Frame::Bin& bin,
                           const TileRect& r, TileScratch& s) {
  detail::TileBuffers& buf = *s.tile;
  using D = hn::ScalableTag<float>;
  const D d;
  const hn::RebindToUnsigned<D> du;
  const hn::RebindToSigned<D> di;
  std::fill(buf.depth, buf.depth + detail::kTilePixels, std::numeric_limits<float>::infinity());
  std::fill(buf.id, buf.id + detail::kTilePixels, 0u);
  const auto one = hn::Set(d, 1.0f);
  const auto near_plane = hn::Set(d, f.near_plane), far_plane = hn::Set(d, f.far_plane);
  const VF<D> iota = hn::Iota(d, 0.0f);
  static_assert(hn::MaxLanes(d) == hn::MaxLanes(di), "NarrowRowSpans' masks are float masks");
  s.spans.clear();
  s.span_start.clear();
  SchedulePendingRows(s, bin.size());
  std::size_t entry = 0;
  for (const std::uint32_t index : bin) {
    StoreRowsDue(f, s);
    PrefetchEntry(f, bin, entry++, false);
    const Triangle& tri = f.triangles[index];
    const auto id = hn::Set(du, tri.id + 1);
    const Plane q_sum = detail::depth_plane(tri);
    s.span_start.push_back(static_cast<std::uint32_t>(s.spans.size()));
    // The depth test of the lanes m of a vector from pixel (x, y) on, w their depths.
    auto depth_test = [&](int x, int y, VF<D> w, hn::Mask<D> m) {
      float* z = buf.depth + r.local(x, y);
      m = hn::And(hn::And(m, hn::Lt(w, hn::LoadU(d, z))),
                  hn::And(hn::Ge(w, near_plane), hn::Le(w, far_plane)));
      hn::BlendedStore(w, m, d, z);
      hn::BlendedStore(id, hn::RebindMask(du, m), du, buf.id + r.local(x, y));
    };
    const TileCrop c = CropToTile(tri, r);
    const bool narrow = NarrowRowSpans(tri, c.ya, c.yb, c.xa, c.xb,
                                       [&](int y, int lo, int hi, auto inside) {
      s.spans.push_back({y, lo, hi});
      const auto q_row = PlaneRowAt(d, q_sum, y, lo);
      const VF<D> dx = hn::Sub(iota, hn::Set(d, static_cast<float>(lo - c.xa)));
      depth_test(c.xa, y, hn::Div(one, PlaneAt(q_row, dx)), hn::RebindMask(d, inside));
    });
    if (narrow) continue;
    ForEachWideRowSpan(tri, c, s, [&](const detail::SpanRow& row) {
      const auto q_row = PlaneRowAt(d, q_sum, row.y, row.lo);
      ForEachVectorOfSpan(d, row, [&](int x, VF<D> dx, auto in_span) {
        depth_test(x, row.y, hn::Div(one, PlaneAt(q_row, dx)), in_span);
      });
    });
  }
  s.span_start.push_back(static_cast<std::uint32_t>(s.spans.size()));
}

inline void FlushQueue(const detail::Draw& draw, TileScratch& s) {
  detail::TileBuffers& buf = *s.tile;
  if (s.queued == 0) return;
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const std::size_t n = (s.queued + N - 1) / N * N;
  const float* in[9];
  for (int k = 0; k < 9; ++k) in[k] = s.queue_in[k];
  float* out[3] = {s.queue_out[0], s.queue_out[1], s.queue_out[2]};
  SelectKernel(draw.key)(draw.params, n, in, out);
  // Back to the tile's pixels: a run of consecutive pixels by one masked store per channel,
  // other vectors lane by lane.
  for (std::size_t j = 0; j < s.runs; ++j) {
    const detail::QueuedRun& run = s.run[j];
    if (run.pixel >= 0) {
      const auto lanes = hn::FirstN(d, run.count);
      for (int c = 0; c < 3; ++c)
        hn::BlendedStore(hn::LoadU(d, s.queue_out[c] + run.first), lanes, d,
                         buf.rgb[c] + run.pixel);
      continue;
    }
    for (std::size_t k = run.first; k < run.first + run.count; ++k) {
      const auto pixel = static_cast<std::size_t>(s.queue_pixel[k]);
      for (int c = 0; c < 3; ++c) buf.rgb[c][pixel] = s.queue_out[c][k];
    }
  }
  s.queued = 0;
  s.runs = 0;
}

inline void ShadingPass(const detail::Frame& f, const detail::Frame::Bin& bin,
                        const TileRect& r, TileScratch& s) {
  detail::TileBuffers& buf = *s.tile;
  using D = hn::ScalableTag<float>;
  const D d;
  const hn::RebindToUnsigned<D> du;
  const hn::RebindToSigned<D> di;
  const std::size_t N = hn::Lanes(d);
  const auto iota_i = hn::Iota(di, 0);
  std::uint32_t queued_draw = 0;
  std::size_t entry = 0;  // the bin entry: its spans are the visibility pass's
  for (const std::uint32_t index : bin) {
    StoreRowsDue(f, s);
    PrefetchEntry(f, bin, entry, true);
    const Triangle& tri = f.triangles[index];
    const std::uint32_t first_span = s.span_start[entry], last_span = s.span_start[entry + 1];
    ++entry;
    if (first_span == last_span) continue;  // no pixel of the tile
    const detail::Draw& draw = f.draws[tri.draw];
    if (s.queued > 0 && tri.draw != queued_draw) FlushQueue(f.draws[queued_draw], s);
    queued_draw = tri.draw;
    const float* a = f.attributes.data() + tri.attr;
    // Equal vertex normals (a flat part of a surface): the normal is N0 itself at every
    // pixel; Σ b'_i·N0 would round each component apart and tilt it by ~1 ulp, which a
    // grazing light's N·L magnifies by 1/(N·L).
    const bool one_normal = draw.shading == model::Shading::phong &&
                            std::equal(a + 9, a + 12, a + 12) && std::equal(a + 9, a + 12, a + 15);
    const auto id = hn::Set(du, tri.id + 1);
    const bool affine = draw.screen_interpolation || SHADEPROOF_FAULT(kAffineInterpolation);
    Plane screen[3];
    if (affine)
      for (int i = 0; i < 3; ++i) screen[i] = detail::screen_barycentric(tri, i);
    for (std::uint32_t span = first_span; span != last_span; ++span) {
      const detail::SpanRow& row = s.spans[span];
      const int y = row.y;
      PlaneRow<D> planes[3];  // the screen barycentrics, or the perspective q_i
      for (int i = 0; i < 3; ++i) planes[i] = PlaneRowAt(d, affine ? screen[i] : tri.q[i], y, row.lo);
      ForEachVectorOfSpan(d, row, [&](int x, VF<D> dx, auto in_span) {
        const std::size_t pixel = r.local(x, y);
        const auto m = hn::And(in_span,
                               hn::RebindMask(d, hn::Eq(hn::LoadU(du, buf.id + pixel), id)));
        if (hn::AllFalse(d, m)) return;
        // The weights b'_i: screen b_i, or perspective (b_i/w_i)/Σ_j(b_j/w_j).
        VF<D> b[3];
        if (affine) {
          for (int i = 0; i < 3; ++i) b[i] = PlaneAt(planes[i], dx);
        } else {
          // w = 1/q_sum as the visibility pass formed it (the same PlaneAt and division, so
          // the same bits) is the depth the pixels this triangle won hold.
          PerspectiveWeightsFromDepth(PlaneAt(planes[0], dx), PlaneAt(planes[1], dx),
                                      PlaneAt(planes[2], dx), hn::LoadU(d, buf.depth + pixel), b);
        }
        auto lerp = [&](const float* v, int stride) {  // Σ b'_i·v_i
          return BarycentricLerp<D>(b[0], b[1], b[2], hn::Set(d, v[0]), hn::Set(d, v[stride]),
                                    hn::Set(d, v[2 * stride]));
        };
        switch (draw.shading) {
          case model::Shading::flat:
            for (int c = 0; c < 3; ++c)
              hn::BlendedStore(hn::Set(d, a[c]), m, d, buf.rgb[c] + pixel);
            return;
          case model::Shading::gouraud:
            for (int c = 0; c < 3; ++c) hn::BlendedStore(lerp(a + c, 3), m, d, buf.rgb[c] + pixel);
            return;
          case model::Shading::phong: {
            // The point as the anchor fl(P0) plus the offset (P0 − fl(P0)) + b1·e1 + b2·e2
            // (frame.hpp); the normal by lerp.
            // Queued by compressing in registers and storing whole vectors (the queue has a
            // vector of padding), not compressed when every lane won; the anchor is the same
            // in every lane.
            const bool all = hn::AllTrue(d, m);
            auto queue = [&](VF<D> v, float* to) {
              hn::StoreU(all ? v : hn::Compress(v, m), d, to + s.queued);
            };
            for (int k = 0; k < 3; ++k) {
              const VF<D> offset = hn::MulAdd(b[1], hn::Set(d, a[3 + k]),
                                              hn::MulAdd(b[2], hn::Set(d, a[6 + k]),
                                                         hn::Set(d, a[18 + k])));
              hn::StoreU(hn::Set(d, a[k]), d, s.queue_in[k] + s.queued);
              queue(offset, s.queue_in[6 + k]);
              queue(one_normal ? hn::Set(d, a[9 + k]) : lerp(a + 9 + k, 3), s.queue_in[3 + k]);
            }
            // Where every pixel of the span's vector won, the lanes are consecutive pixels
            // from `pixel` on (a run); otherwise their pixels are queued too.
            const std::size_t count = hn::CountTrue(d, m);
            const bool run = count == hn::CountTrue(d, in_span);
            s.run[s.runs++] = {static_cast<std::uint32_t>(s.queued), static_cast<std::uint32_t>(count),
                               run ? static_cast<std::int32_t>(pixel) : -1};
            if (!run) {
              const auto pixels = hn::Add(iota_i, hn::Set(di, static_cast<std::int32_t>(pixel)));
              hn::StoreU(hn::Compress(pixels, hn::RebindMask(di, m)), di, s.queue_pixel + s.queued);
            }
            s.queued += count;
            if (s.queued + N > detail::kQueueSize) FlushQueue(draw, s);
            return;
          }
        }
      });
    }
  }
  if (s.queued > 0) FlushQueue(f.draws[queued_draw], s);
}

inline TileRect TileRectOf(const detail::Frame& f, int tile) {
  const int tx = tile % f.tiles_x, ty = tile / f.tiles_x;
  return {tx * kTileSize, ty * kTileSize, std::min(f.width, (tx + 1) * kTileSize) - 1,
          std::min(f.height, (ty + 1) * kTileSize) - 1};
}

// A tile's passes, the previous tile of this scratch stored meanwhile; the tile itself is left
// pending (ForEachTile stores the last one).
inline void RenderTile(const detail::Frame& f, int tile, TileScratch& s, model::Image& image) {
  const TileRect r = TileRectOf(f, tile);
  const detail::Frame::Bin bin = f.bin(tile);
  VisibilityPass(f, bin, r, s);
  ShadingPass(f, bin, r, s);
  StorePendingTile(f, s);  // the previous tile's last rows
  detail::PendingStore& p = s.pending;
  p.from = s.tile;
  p.x0 = r.x0, p.y0 = r.y0, p.x1 = r.x1, p.y1 = r.y1, p.next = r.y0;
  p.image = &image;
  s.swap_buffers();
}

// One tile pass alone (benchmarks): the visibility pass; the visibility and shading passes
// (the second needs the first's buffers); or the store, of whatever the scratch holds.
inline void RenderTilePass(const detail::Frame& f, int tile, TileScratch& s, model::Image& image,
                           detail::TileCounts& counts, detail::TilePass pass) {
  const TileRect r = TileRectOf(f, tile);
  const detail::Frame::Bin bin = f.bin(tile);
  switch (pass) {
    case detail::TilePass::visibility: VisibilityPass(f, bin, r, s); break;
    case detail::TilePass::visibility_and_shading:
      VisibilityPass(f, bin, r, s);
      ShadingPass(f, bin, r, s);
      break;
    case detail::TilePass::store: StoreTile(f, r, s, image, counts); break;
  }
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
