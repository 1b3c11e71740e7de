// The fast path's per-target code, following Highway's skeleton: this file is compiled once
// per target by foreach_target.h; each target fills a Backend (backend.hpp) and the HWY_ONCE
// part dispatches to the best one, or to the one asked for.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "render.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/cache_control.h"
#include "hwy/highway.h"
#include "backend.hpp"
#include "raster-inl.h"
#include "setup-inl.h"
#include "vertices-inl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {

// Vertices [v, end) rounded to float into the SoA channels to[0..5] (p then n, at the
// vertex's index), as many as fill whole vectors of doubles; returns the first one left.
// A vertex is two 3-vectors, so a 3-way de-interleave of two vectors' worth gives each
// component of p in the even lanes and of n in the odd ones; each is rounded once
// (DemoteTo, round to nearest: static_cast<float>'s bits).
inline std::size_t VerticesToFloatSoA(const detail::WorldVertex* vertices, std::size_t v,
                                      std::size_t end, float* const to[6]) {
#if HWY_TARGET == HWY_SCALAR
  (void)vertices, (void)end, (void)to;
  return v;
#else
  const hn::ScalableTag<double> dd;
  const hn::Rebind<float, decltype(dd)> df;
  const std::size_t N = hn::Lanes(dd);  // vertices per step
  static_assert(sizeof(detail::WorldVertex) == 6 * sizeof(double), "p, n: six doubles");
  for (; v + N <= end; v += N) {
    const double* from = vertices[v].p.data();
    hn::Vec<decltype(dd)> lo[3], hi[3];  // vertices v .. v + N/2 − 1, then the rest
    hn::LoadInterleaved3(dd, from, lo[0], lo[1], lo[2]);
    hn::LoadInterleaved3(dd, from + 3 * N, hi[0], hi[1], hi[2]);
    for (int k = 0; k < 3; ++k) {
      hn::StoreU(hn::DemoteTo(df, hn::ConcatEven(dd, hi[k], lo[k])), df, to[k] + v);
      hn::StoreU(hn::DemoteTo(df, hn::ConcatOdd(dd, hi[k], lo[k])), df, to[3 + k] + v);
    }
  }
  return v;
#endif
}

// Lights every flat face (at p0, face normal) and Gouraud vertex of the frame, SIMD over the
// vertices, with the draw's own kernel: in parallel over blocks of whole vectors (lanes are
// independent, so the colours do not depend on the blocks), through the frame's SoA buffer.
void LightVertices(detail::Frame& f) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  constexpr std::size_t kBlock = 4096;  // vertices per task, a multiple of every lane count
  for (detail::Draw& draw : f.draws) {
    if (draw.shading == model::Shading::phong) continue;
    const std::size_t n = draw.vertices.size();
    const std::size_t padded = (n + N - 1) / N * N;
    std::vector<float>& soa = f.vertex_soa;
    soa.resize(9 * padded);
    draw.vertex_colors.resize(n);
    const auto kernel = SelectKernel(draw.key);
    std::atomic<bool> nonfinite{false};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (padded + kBlock - 1) / kBlock),
                      [&](const tbb::blocked_range<std::size_t>& blocks) {
      for (std::size_t block = blocks.begin(); block != blocks.end(); ++block) {
        const std::size_t first = block * kBlock, last = std::min(padded, first + kBlock);
        float* to[6];
        for (int k = 0; k < 6; ++k) to[k] = soa.data() + k * padded;
        for (std::size_t v = VerticesToFloatSoA(draw.vertices.data(), first, std::min(last, n), to);
             v < last; ++v)
          for (int k = 0; k < 3; ++k) {  // padding lanes: the last vertex again
            const detail::WorldVertex& wv = draw.vertices[std::min(v, n - 1)];
            soa[k * padded + v] = static_cast<float>(wv.p[k]);
            soa[(3 + k) * padded + v] = static_cast<float>(wv.n[k]);
          }
        const float* in[9] = {};  // no offsets: the vertices are the points
        float* out[3];
        for (int k = 0; k < 6; ++k) in[k] = soa.data() + k * padded + first;
        for (int k = 0; k < 3; ++k) out[k] = soa.data() + (6 + k) * padded + first;
        kernel(draw.params, last - first, in, out);
        const hn::ScalableTag<float> df;
        auto finite = hn::FirstN(df, N);
        for (std::size_t v = 0; v < last - first; v += N)
          for (const float* channel : out)
            finite = hn::And(finite, hn::IsFinite(hn::LoadU(df, channel + v)));
        if (!hn::AllTrue(df, finite)) nonfinite.store(true, std::memory_order_relaxed);
        for (std::size_t v = first; v < std::min(last, n); ++v)
          draw.vertex_colors[v] = {out[0][v - first], out[1][v - first], out[2][v - first]};
      }
    });
    draw.colours_finite = !nonfinite.load();
  }
}

// Calls tile(t, scratch, counts) for every tile t of the workspace's frame, in parallel (in
// the caller's task arena), each range of tiles with its thread's scratch and its own counts,
// then stores the tiles the scratches left pending (RenderTile) and fences the streamed
// stores before the image is read. The counts are integer sums, the same in any order: each
// range adds its own to the returned total, and so does each scratch's pending store
// (nothing allocated).
template <class Tile>
detail::TileCounts ForEachTile(detail::Workspace& w, const Tile& tile) {
  const detail::Frame& f = w.frame;
  std::atomic<std::uint64_t> covered{0}, nonfinite{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, f.tiles_x * f.tiles_y, 1),
                    [&](const tbb::blocked_range<int>& r) {
    detail::TileScratch& s = *w.scratch.local();
    detail::TileCounts here;
    for (int t = r.begin(); t != r.end(); ++t) tile(t, s, here);
    hwy::FlushStream();
    covered.fetch_add(here.covered, std::memory_order_relaxed);
    nonfinite.fetch_add(here.nonfinite, std::memory_order_relaxed);
  });
  detail::TileCounts total;
  total.covered = covered.load();
  total.nonfinite = nonfinite.load();
  for (auto& scratch : w.scratch) {  // each thread's last tile, here on this one
    StorePendingTile(f, *scratch);
    detail::PendingStore& p = scratch->pending;
    total.covered += p.counts.covered;
    total.nonfinite += p.counts.nonfinite;
    p.counts = {};
  }
  hwy::FlushStream();
  return total;
}

// Each tile's pixels depend only on its bin, so the image is identical for any thread count.
void RenderTiles(detail::Workspace& w, model::Image& image, detail::TileCounts* counts) {
  const detail::TileCounts total =
      ForEachTile(w, [&](int t, detail::TileScratch& s, detail::TileCounts&) {
        RenderTile(w.frame, t, s, image);  // its pixels counted by the scratch's pending store
      });
  counts->covered += total.covered;
  counts->nonfinite += total.nonfinite;
}

void TilePassAlone(detail::Workspace& w, model::Image& image, detail::TilePass pass) {
  ForEachTile(w, [&](int t, detail::TileScratch& s, detail::TileCounts& here) {
    RenderTilePass(w.frame, t, s, image, here, pass);
  });
}

void ShadePointsWith(const detail::KernelKey& key, const detail::DrawParams& params,
                     std::size_t n, const float* const* in, float* const* out) {
  SelectKernel(key)(params, n, in, out);
}

// A loop of independent FMAs on 8 vectors (enough to cover the FMA latency): 2 flops per
// lane per FMA. Returns a lane sum so the loop is not optimised away.
double FmaPeakLoop(std::size_t iterations) {
  const hn::ScalableTag<float> d;
  VF<decltype(d)> acc[8];
  for (int k = 0; k < 8; ++k) acc[k] = hn::Set(d, 1.0f + 0.01f * static_cast<float>(k));
  const auto a = hn::Set(d, 0.999999f), b = hn::Set(d, 1e-7f);
  for (std::size_t i = 0; i < iterations; ++i)
    for (auto& v : acc) v = hn::MulAdd(v, a, b);
  auto sum = acc[0];
  for (int k = 1; k < 8; ++k) sum = hn::Add(sum, acc[k]);
  return static_cast<double>(hn::GetLane(sum));
}

int NarrowRowSpansInto(const Triangle& tri, int ya, int yb, int xa, int xb,
                       detail::SpanRow* out) {
  int n = 0;
  const bool narrow =
      NarrowRowSpans(tri, ya, yb, xa, xb, [&](int y, int lo, int hi, auto) { out[n++] = {y, lo, hi}; });
  return narrow ? n : -1;
}

const detail::Backend* GetBackend() {
  static const detail::Backend backend = {
      hwy::TargetName(HWY_TARGET),
      {&WorldPositions, &WorldVerticesWithNormals, &ProjectVertices},
      &LightVertices,        &SetUpBatch,           &RenderTiles,
      &TilePassAlone,              &ShadePointsWith,      &NarrowRowSpansInto,
      hn::Lanes(hn::ScalableTag<float>()),                &FmaPeakLoop,
      hn::Lanes(hn::ScalableTag<double>()) >= 4};
  return &backend;
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <mutex>
#include <vector>

namespace shadeproof::fast {
HWY_EXPORT(GetBackend);

namespace detail {
namespace {

Target to_target(std::int64_t hwy_target) {
  switch (hwy_target) {
    case HWY_AVX3: return Target::avx3;
    case HWY_AVX2: return Target::avx2;
    case HWY_SSE4: return Target::sse4;
    case HWY_SSSE3: return Target::ssse3;
    default: return Target::scalar;
  }
}

struct Entry {
  Target target;
  const Backend* backend;
};

// One backend per compiled target this CPU supports, best first: found once by forcing each
// target in turn, then the caller's forcing (if any) is put back.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> out;
    const std::int64_t saved = hwy::SupportedTargets();
    for (const std::int64_t t : hwy::SupportedAndGeneratedTargets()) {
      if (t == HWY_EMU128 && !out.empty() && out.back().target == Target::scalar) continue;
      hwy::SetSupportedTargetsForTest(t);
      out.push_back({to_target(t), HWY_DYNAMIC_DISPATCH(GetBackend)()});
    }
    hwy::SetSupportedTargetsForTest(saved);
    return out;
  }();
  return table;
}

}  // namespace

const Backend& dispatched_backend() { return *HWY_DYNAMIC_DISPATCH(GetBackend)(); }

const Backend* backend_for(Target target) {
  if (target == Target::automatic) return &dispatched_backend();
  for (const Entry& e : entries())
    if (e.target == target) return e.backend;
  return nullptr;
}

}  // namespace detail

std::vector<Target> supported_targets() {
  std::vector<Target> out;
  for (const auto& e : detail::entries()) out.push_back(e.target);
  return out;
}

}  // namespace shadeproof::fast
#endif  // HWY_ONCE
