// Binning (fast/src/binning.cpp): every tile's bin lists exactly the triangles whose tile box
// touches it, in ascending index, as a direct scan of the boxes gives — on boxes made to reach
// every path: long runs of triangles in one tile (counted and placed as runs), runs broken by
// boxes of several tiles (among them the run's own tile) and by gaps (empty boxes), single
// triangles alternating between tiles, and runs across the binning's chunks.
#include "frame.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace shadeproof::fast::testing {
namespace {

TEST(Binning, ListsEveryTileTouchedInAscendingOrder) {
  detail::Frame f;
  f.width = 1000;  // 16 × 9 tiles, the last column and row partial
  f.height = 540;
  const std::uint32_t tiles_x = 16, tiles_y = 9;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> tx(0, tiles_x - 1), ty(0, tiles_y - 1),
      kind(0, 9), length(1, 40), extent(1, 2);
  std::vector<detail::TileBox> boxes;
  while (boxes.size() < 100000) {
    const std::uint32_t x = tx(rng), y = ty(rng);
    switch (kind(rng)) {
      case 0:  // a gap
        boxes.push_back({0, 1, 0, 0});
        break;
      case 1:
      case 2: {  // several tiles
        const std::uint32_t x1 = std::min(tiles_x - 1, x + extent(rng));
        const std::uint32_t y1 = std::min(tiles_y - 1, y + extent(rng));
        boxes.push_back({x, y, x1, y1});
        break;
      }
      default: {  // a run in one tile
        const std::uint32_t run = length(rng);
        for (std::uint32_t k = 0; k < run; ++k) boxes.push_back({x, y, x, y});
      }
    }
  }
  f.tile_box = boxes;
  f.triangles.resize(boxes.size());  // unread: binning reads only the boxes
  detail::bin_triangles(f);
  ASSERT_EQ(f.tiles_x, static_cast<int>(tiles_x));
  ASSERT_EQ(f.tiles_y, static_cast<int>(tiles_y));
  std::size_t entries = 0, multi = 0;
  for (std::uint32_t t = 0; t < tiles_x * tiles_y; ++t) {
    const std::uint32_t x = t % tiles_x, y = t / tiles_x;
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
      const detail::TileBox& b = boxes[i];
      if (b[0] <= x && x <= b[2] && b[1] <= y && y <= b[3]) expected.push_back(i);
    }
    const detail::Frame::Bin bin = f.bin(static_cast<int>(t));
    const std::vector<std::uint32_t> got(bin.begin(), bin.end());
    ASSERT_EQ(got, expected) << "tile " << t;
    entries += got.size();
  }
  for (const detail::TileBox& b : boxes) multi += b[1] <= b[3] && (b[0] != b[2] || b[1] != b[3]);
  EXPECT_EQ(entries, f.bin_items.size());
  EXPECT_GT(multi, 1000u);  // the runs are broken often
}

}  // namespace
}  // namespace shadeproof::fast::testing
