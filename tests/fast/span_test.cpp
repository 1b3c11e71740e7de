// The rasterizer's row spans (fast/src/span.hpp): RowSpans, which carries each edge's bound
// from row to row, gives exactly row_span's span on every row, for triangles of every shape
// (edges horizontal, vertical, steep, shallow; top-left and not) and every crop of the rows.
#include "span.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>

namespace shadeproof::fast::detail {
namespace {

// A set-up triangle as triangle_setup.cpp orients it (doubled area < 0) with its top-left
// flags; coordinates in 1/256 pixel.
Triangle oriented(std::int32_t X[3], std::int32_t Y[3]) {
  const std::int64_t area = (std::int64_t{X[1]} - X[0]) * (std::int64_t{Y[2]} - Y[0]) -
                            (std::int64_t{X[2]} - X[0]) * (std::int64_t{Y[1]} - Y[0]);
  if (area > 0) std::swap(X[1], X[2]), std::swap(Y[1], Y[2]);
  Triangle t{};
  for (int i = 0; i < 3; ++i) t.X[i] = X[i], t.Y[i] = Y[i];
  t.top_left = 0;
  for (int e = 0; e < 3; ++e) {
    const int j = (e + 1) % 3;
    const std::int64_t dX = std::int64_t{t.X[j]} - t.X[e], dY = std::int64_t{t.Y[j]} - t.Y[e];
    if ((dY == 0 && dX < 0) || dY > 0) t.top_left |= static_cast<std::uint8_t>(1 << e);
  }
  return t;
}

TEST(RowSpans, EqualRowSpanOnEveryRow) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> coordinate(-3000, 70000), snap(0, 3);
  std::size_t rows = 0, nonempty = 0;
  for (int n = 0; n < 20000; ++n) {
    std::int32_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
      X[i] = coordinate(rng), Y[i] = coordinate(rng);
      // Often on a pixel centre's grid or sharing a coordinate: horizontal and vertical
      // edges, and edges through pixel centres, where the top-left rule decides.
      if (snap(rng) == 0) X[i] = X[i] / 256 * 256 + 128;
      if (snap(rng) == 0) Y[i] = Y[i] / 256 * 256 + 128;
    }
    if (snap(rng) == 0) Y[1] = Y[0];
    if (snap(rng) == 0) X[2] = X[1];
    const Triangle t = oriented(X, Y);
    const int y_first = std::min({Y[0], Y[1], Y[2]}) / 256 - 2;
    const int y_last = std::max({Y[0], Y[1], Y[2]}) / 256 + 2;
    const int x_min = std::min({X[0], X[1], X[2]}) / 256 - 1 + n % 5;
    const int x_max = std::max({X[0], X[1], X[2]}) / 256 + 1 - n % 3;
    RowSpans walk(t, y_first, x_min, x_max);
    for (int y = y_first; y <= y_last; ++y) {
      int lo = 0, hi = 0, want_lo = 0, want_hi = 0;
      const bool got = walk.next(lo, hi);
      const bool want = row_span(t, y, x_min, x_max, want_lo, want_hi);
      ASSERT_EQ(got, want) << "triangle " << n << " row " << y;
      if (want) {
        ASSERT_EQ(lo, want_lo) << "triangle " << n << " row " << y;
        ASSERT_EQ(hi, want_hi) << "triangle " << n << " row " << y;
        ++nonempty;
      }
      ++rows;
    }
  }
  EXPECT_GT(nonempty, rows / 4);  // the comparison is mostly of real spans
}

}  // namespace
}  // namespace shadeproof::fast::detail
