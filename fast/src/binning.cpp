// Binning: each set-up triangle is listed in every tile its pixel bounding box touches
// (Frame::tile_box, from the set-up).
// Bins are one array (Frame::bin_items, tile t from bin_start[t]). In parallel over fixed
// chunks of triangles: each chunk counts its entries per tile, the counts give every chunk
// its place in every bin (chunks in order), and each chunk writes its triangles there in
// order. So every bin lists its triangles in ascending primitive id, for any thread count
// (the depth test's lower-id tie rule relies on it).
#include "frame.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace shadeproof::fast::detail {
namespace {

constexpr std::size_t kChunk = 16384;  // triangles per chunk (fixed: the order never depends on it)

// The tiles of a triangle's box, from Frame::tile_box (16 bytes, written by the set-up)
// rather than from the 128-byte triangle.
template <class Visit>
void for_each_tile(const std::array<std::uint32_t, 4>& box, Visit&& visit) {
  for (std::uint32_t ty = box[1]; ty <= box[3]; ++ty)
    for (std::uint32_t tx = box[0]; tx <= box[2]; ++tx) visit(ty, tx);
}

}  // namespace

void bin_triangles(Frame& frame) {
  frame.tiles_x = (frame.width + kTileSize - 1) / kTileSize;
  frame.tiles_y = (frame.height + kTileSize - 1) / kTileSize;
  const std::size_t tiles = static_cast<std::size_t>(frame.tiles_x) * frame.tiles_y;
  const std::size_t n = frame.triangles.size();
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  // cursor[c·tiles + t]: chunk c's count in tile t, then its next position in bin_items.
  std::vector<std::uint32_t>& cursor = frame.bin_cursor;
  cursor.assign(chunks * tiles, 0u);
  const auto tiles_x = static_cast<std::size_t>(frame.tiles_x);
  // Consecutive triangles of one tile alone (a mesh's neighbours) are counted and placed as a
  // run kept in registers: incremented in memory, each would wait for the previous one's
  // store. A box of one tile is a run's; any other flushes the run first.
  constexpr std::size_t kNone = ~std::size_t{0};
  auto single_tile = [tiles_x](const TileBox& box) {
    return box[0] == box[2] && box[1] == box[3] ? std::size_t{box[1]} * tiles_x + box[0] : kNone;
  };
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::uint32_t* count = cursor.data() + c * tiles;
    const std::size_t last = std::min(n, (c + 1) * kChunk);
    std::size_t run_tile = kNone;
    std::uint32_t run = 0;
    for (std::size_t i = c * kChunk; i < last; ++i) {
      const std::size_t t = single_tile(frame.tile_box[i]);
      if (t != kNone && t == run_tile) {
        ++run;
        continue;
      }
      if (run_tile != kNone) count[run_tile] += run;
      run_tile = t;
      run = 1;
      if (t == kNone)
        for_each_tile(frame.tile_box[i], [&](std::uint32_t ty, std::uint32_t tx) {
          ++count[std::size_t{ty} * tiles_x + tx];
        });
    }
    if (run_tile != kNone) count[run_tile] += run;
  });
  frame.bin_start.assign(tiles + 1, 0u);
  std::uint32_t total = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    frame.bin_start[t] = total;
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::uint32_t k = cursor[c * tiles + t];
      cursor[c * tiles + t] = total;
      total += k;
    }
  }
  frame.bin_start[tiles] = total;
  frame.bin_items.resize(total);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::uint32_t* next = cursor.data() + c * tiles;
    std::uint32_t* items = frame.bin_items.data();
    const std::size_t last = std::min(n, (c + 1) * kChunk);
    std::size_t run_tile = kNone;
    std::uint32_t at = 0;  // the run's next position in its bin
    for (std::size_t i = c * kChunk; i < last; ++i) {
      const std::size_t t = single_tile(frame.tile_box[i]);
      if (t == kNone || t != run_tile) {
        if (run_tile != kNone) next[run_tile] = at;
        run_tile = t;
        if (t != kNone) at = next[t];
      }
      if (t != kNone) {
        items[at++] = static_cast<std::uint32_t>(i);
        continue;
      }
      for_each_tile(frame.tile_box[i], [&](std::uint32_t ty, std::uint32_t tx) {
        items[next[std::size_t{ty} * tiles_x + tx]++] = static_cast<std::uint32_t>(i);
      });
    }
    if (run_tile != kNone) next[run_tile] = at;
  });
}

}  // namespace shadeproof::fast::detail
