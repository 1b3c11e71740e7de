// Binning: each set-up triangle is listed in every tile its pixel bounding box touches.
// Triangles are appended in ascending primitive id, so every bin is ascending too (the depth
// test's lower-id tie rule relies on it).
#include "frame.hpp"

namespace shadeproof::fast::detail {

void bin_triangles(Frame& frame) {
  frame.tiles_x = (frame.width + kTileSize - 1) / kTileSize;
  frame.tiles_y = (frame.height + kTileSize - 1) / kTileSize;
  frame.bins.assign(static_cast<std::size_t>(frame.tiles_x) * frame.tiles_y, {});
  for (std::uint32_t i = 0; i < frame.triangles.size(); ++i) {
    const Triangle& t = frame.triangles[i];
    for (int ty = t.y0 / kTileSize; ty <= t.y1 / kTileSize; ++ty)
      for (int tx = t.x0 / kTileSize; tx <= t.x1 / kTileSize; ++tx)
        frame.bins[static_cast<std::size_t>(ty) * frame.tiles_x + tx].push_back(i);
  }
}

}  // namespace shadeproof::fast::detail
