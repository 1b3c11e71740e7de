// Per-thread scratch of one tile: depth and id buffers (pass 1), colour (pass 2), twice (the
// previous tile's are stored into the image while the next tile's passes run), and the queue
// of surface points waiting for the per-pixel shading kernel (plain data); and the Workspace
// a Renderer keeps between frames.
#pragma once

#include "frame.hpp"

#include "shadeproof/model/image.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace shadeproof::fast::detail {

inline constexpr std::size_t kTilePixels = kTileSize * kTileSize;
inline constexpr std::size_t kPad = 64;         // ≥ the widest vector: loads past a row end
inline constexpr std::size_t kQueueSize = 1024;  // points shaded per kernel call (at most)

// Queued points of one vector of a span: queue positions [first, first + count) are the
// pixels pixel, pixel + 1, … (a run), or, when pixel < 0, those listed in queue_pixel.
struct QueuedRun {
  std::uint32_t first, count;
  std::int32_t pixel;
};

// One pixel row of a triangle in the tile: the pixels [lo, hi] of row y (row_span).
struct SpanRow {
  std::int32_t y, lo, hi;
};

struct TileCounts {
  std::uint64_t covered = 0;
  std::uint64_t nonfinite = 0;
};

// A tile's pixels as its passes form them: depth and id (pass 1), colour (pass 2).
struct alignas(64) TileBuffers {
  float depth[kTilePixels + kPad];
  std::uint32_t id[kTilePixels + kPad];  // primitive id + 1, 0 = none
  float rgb[3][kTilePixels + kPad];
};

// A finished tile whose rows are still to be stored into the image: stored a few rows at a
// time between the next tile's triangles, so that the writes drain to memory while the
// processor computes. Stored in one go after each tile, the 24 bytes a pixel of a 1080p frame
// (50 MB) cost scene (a) with one light ~1 ms of its ~4.5 (measured with the store left out:
// 3.5); spread so, its frame went 4.13–4.17 → 3.81–3.89 ms (2 threads), scene (b) unchanged.
struct PendingStore {
  const TileBuffers* from = nullptr;  // none pending
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the tile's pixels
  int next = 0;                       // its next row to store, y0 ≤ next ≤ y1 + 1
  model::Image* image = nullptr;
  int step = 1, rows_per = 1, countdown = 1;  // rows_per rows every step bin entries
  // The rows stored so far: a thread's last tile stays pending from one range of tiles to
  // the next one it takes (ranges are often a single tile), and after its last range until
  // the tiles are done (ForEachTile), so the counts are collected there.
  TileCounts counts;
};

struct alignas(64) TileScratch {
  TileBuffers buffers[2];
  TileBuffers* tile = &buffers[0];  // the tile being rendered's (the other may be pending)
  PendingStore pending;
  float queue_in[9][kQueueSize + kPad];  // anchor P0, N, offset P − P0 of the queued points
  float queue_out[3][kQueueSize + kPad];
  std::int32_t queue_pixel[kQueueSize + kPad];
  std::size_t queued = 0;
  QueuedRun run[kQueueSize];  // at least one point each
  std::size_t runs = 0;
  // The visibility pass's row spans, for the shading pass: bin entry j's rows are
  // spans[span_start[j] .. span_start[j + 1]). Cleared per tile, never shrunk.
  std::vector<SpanRow> spans;
  std::vector<std::uint32_t> span_start;

  TileScratch() {
    for (auto& row : queue_in)
      for (float& v : row) v = 0.0f;
    for (auto& row : queue_out)
      for (float& v : row) v = 0.0f;
    for (auto& v : queue_pixel) v = 0;
  }
  TileScratch(const TileScratch&) = delete;
  TileScratch& operator=(const TileScratch&) = delete;

  // The other buffers become the tile's.
  void swap_buffers() { tile = tile == &buffers[0] ? &buffers[1] : &buffers[0]; }
};

// A tile pass run alone (Backend::tile_pass, for benchmarks).
enum class TilePass { visibility, visibility_and_shading, store };

// What a Renderer keeps from frame to frame: the frame's vectors (cleared, never shrunk) and
// one tile scratch per worker thread, so that a repeated frame allocates nothing and takes no
// page faults (each scratch is first touched by the thread that uses it).
struct Workspace {
  Frame frame;
  tbb::enumerable_thread_specific<std::unique_ptr<TileScratch>> scratch{
      [] { return std::make_unique<TileScratch>(); }};
};

}  // namespace shadeproof::fast::detail
