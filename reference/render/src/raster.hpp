// Raster visibility per tile (docs/conventions.md, "Raster visibility", steps 7–8), then
// deferred shading of each pixel's winning fragment. Tiles are independent and visit the
// triangles overlapping them in primitive-id order, so the image does not depend on the
// thread count.
#pragma once

#include "job.hpp"
#include "parallel.hpp"
#include "setup.hpp"
#include "store.hpp"
#include "surface.hpp"

#include "shadeproof/formulas/interpolation.hpp"

#include <algorithm>
#include <atomic>
#include <vector>

namespace shadeproof::reference {

inline constexpr int kTileSize = 32;

// b_i = E_i/A' at a pixel centre: exact integers, one rounding each in S.
template <class S>
std::array<S, 3> screen_barycentrics(const EdgeValues& e, std::int64_t area) {
  const S a = formulas::from_double<S>(static_cast<double>(area));
  return {formulas::from_double<S>(static_cast<double>(e.e[0])) / a,
          formulas::from_double<S>(static_cast<double>(e.e[1])) / a,
          formulas::from_double<S>(static_cast<double>(e.e[2])) / a};
}

// Step 8: w = 1 / Σ_i (b_i/w_i), the depth of the planar triangle along the pixel's ray.
template <class S>
S fragment_depth(const std::array<S, 3>& b, const std::array<S, 3>& w) {
  return S(1) / (b[0] / w[0] + b[1] / w[1] + b[2] / w[2]);
}

// The original triangle's barycentrics at a pixel: the sub-triangle's weights (perspective
// b_i' = (b_i/w_i)/Σ(b_j/w_j), or screen b_i) composed with its vertices' barycentrics.
template <class S>
std::array<S, 3> original_barycentrics(const ScreenTriangle<S>& t, const std::array<S, 3>& b,
                                       model::Interpolation interpolation) {
  std::array<S, 3> bp = b;
  if (interpolation == model::Interpolation::perspective)
    bp = formulas::perspective_weights(b[0], b[1], b[2], t.w[0], t.w[1], t.w[2]);
  std::array<S, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = bp[0] * t.bary[0][k] + bp[1] * t.bary[1][k] + bp[2] * t.bary[2][k];
  return c;
}

template <class S>
void render_raster(const SceneS<S>& sc, const Job& job, model::Image& image, JobCounts& counts) {
  const int W = sc.camera.width_px, H = sc.camera.height_px;
  const model::Scene& scene = *sc.scene;

  // Set-up, in parallel over objects' triangle ranges, concatenated in id order.
  std::vector<std::pair<std::size_t, std::size_t>> chunks;  // (object, first triangle)
  constexpr std::size_t kChunk = 256;
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    if (scene.objects[o].kind == model::ObjectKind::mesh)
      for (std::size_t i = 0; i < scene.objects[o].mesh.triangles.size(); i += kChunk)
        chunks.emplace_back(o, i);
  std::vector<std::vector<ScreenTriangle<S>>> chunk_triangles(chunks.size());
  std::vector<SetupCounts> chunk_counts(chunks.size());
  const double mid = job.progress_from + 0.1 * (job.progress_to - job.progress_from);
  run_parallel(chunks.size(), job.threads, job.progress, job.progress_from, mid,
               [&](std::size_t c) {
                 const TaskPrecision<S> precision(job.bits);
                 const auto [o, first] = chunks[c];
                 const std::size_t n = scene.objects[o].mesh.triangles.size();
                 std::vector<ScreenTriangle<S>> local;
                 for (std::size_t i = first; i < std::min(n, first + kChunk); ++i)
                   setup_triangle(sc, o, i, local, chunk_counts[c]);
                 chunk_triangles[c] = std::move(local);
               });
  SetupCounts setup;
  for (const auto& c : chunk_counts) setup.add(c);
  counts.triangles = setup.triangles;
  counts.zero_area = setup.zero_area;
  counts.culled = setup.culled;
  counts.clipped = setup.clipped;
  counts.dropped = setup.dropped;

  // Bin sub-triangles to tiles by their pixel bounds, in id order.
  const int tiles_x = (W + kTileSize - 1) / kTileSize, tiles_y = (H + kTileSize - 1) / kTileSize;
  std::vector<std::vector<const ScreenTriangle<S>*>> bins(
      static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y));
  for (const auto& chunk : chunk_triangles)
    for (const ScreenTriangle<S>& t : chunk)
      for (int ty = t.y0 / kTileSize; ty <= t.y1 / kTileSize; ++ty)
        for (int tx = t.x0 / kTileSize; tx <= t.x1 / kTileSize; ++tx)
          bins[static_cast<std::size_t>(ty * tiles_x + tx)].push_back(&t);

  std::vector<StoreCounts> tile_counts(bins.size());
  std::vector<std::uint64_t> tile_boundary(bins.size(), 0);
  run_parallel(bins.size(), job.threads, job.progress, mid, job.progress_to, [&](std::size_t tile) {
    const TaskPrecision<S> precision(job.bits);
    const int px0 = static_cast<int>(tile % static_cast<std::size_t>(tiles_x)) * kTileSize;
    const int py0 = static_cast<int>(tile / static_cast<std::size_t>(tiles_x)) * kTileSize;
    const int px1 = std::min(W, px0 + kTileSize), py1 = std::min(H, py0 + kTileSize);
    const int tw = px1 - px0;
    const std::size_t n = static_cast<std::size_t>(tw) * static_cast<std::size_t>(py1 - py0);
    std::vector<const ScreenTriangle<S>*> winner(n, nullptr);
    std::vector<S> depth(n);
    // Visibility: covered when inside (top-left rule), near ≤ w ≤ far, and nearer than what
    // is stored; triangles come in id order, so on equal depth the lower id stays.
    for (const ScreenTriangle<S>* t : bins[tile]) {
      const EdgeSetup edges(t->v);
      for (int y = std::max(py0, t->y0); y <= std::min(py1 - 1, t->y1); ++y)
        for (int x = std::max(px0, t->x0); x <= std::min(px1 - 1, t->x1); ++x) {
          if (job.mask && !(*job.mask)[image.index(x, y)]) continue;
          const EdgeValues e = edges.at(pixel_centre(x, y));
          if (!edges.inside(e)) continue;
          const S w = fragment_depth(screen_barycentrics<S>(e, t->area), t->w);
          if (!(w >= sc.camera.near_plane && w <= sc.camera.far_plane)) continue;
          const std::size_t i = static_cast<std::size_t>((y - py0) * tw + (x - px0));
          if (winner[i] == nullptr || w < depth[i]) {
            winner[i] = t;
            depth[i] = w;
          }
        }
    }
    // Shading of the winners.
    SurfaceShader<S> shader(sc);
    for (int y = py0; y < py1; ++y)
      for (int x = px0; x < px1; ++x) {
        const std::size_t i = static_cast<std::size_t>((y - py0) * tw + (x - px0));
        const ScreenTriangle<S>* t = winner[i];
        if (t == nullptr) continue;
        const std::array<S, 3> b =
            screen_barycentrics<S>(EdgeSetup(t->v).at(pixel_centre(x, y)), t->area);
        const model::Object& obj = scene.objects[t->object];
        const std::array<S, 3> c = original_barycentrics(*t, b, obj.interpolation);
        Sight<S> sight;
        std::array<S, 3> perspective_c;
        if (obj.interpolation == model::Interpolation::screen &&
            sc.materials[static_cast<std::size_t>(obj.material)].texture.kind !=
                model::TextureKind::none) {
          perspective_c = original_barycentrics(*t, b, model::Interpolation::perspective);
          sight.texture_c = &perspective_c;
        }
        const std::uint64_t before = shader.texture_near_boundary();
        const ShadedPoint<S> p = shader.triangle(t->object, t->local, c, sight);
        if (shader.texture_near_boundary() != before) ++tile_boundary[tile];
        store_pixel(image, image.index(x, y), p.color, depth[i], t->id, tile_counts[tile]);
      }
  });
  for (const auto& c : tile_counts) {
    counts.covered += c.covered;
    counts.nonfinite += c.nonfinite;
  }
  for (const std::uint64_t b : tile_boundary) counts.texture_boundary += b;
}

}  // namespace shadeproof::reference
