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
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::uint32_t* count = cursor.data() + c * tiles;
    const std::size_t last = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < last; ++i)
      for_each_tile(frame.tile_box[i], [&](std::uint32_t ty, std::uint32_t tx) {
        ++count[std::size_t{ty} * tiles_x + tx];
      });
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
    const std::size_t last = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < last; ++i)
      for_each_tile(frame.tile_box[i], [&](std::uint32_t ty, std::uint32_t tx) {
        frame.bin_items[next[std::size_t{ty} * tiles_x + tx]++] =
            static_cast<std::uint32_t>(i);
      });
  });
}

}  // namespace shadeproof::fast::detail
