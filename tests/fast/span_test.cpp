// The rasterizer's row spans (fast/src/span.hpp): RowSpans, which carries each edge's bound
// from row to row, gives exactly row_span's span on every row, for triangles of every shape
// (edges horizontal, vertical, steep, shallow; top-left and not) and every crop of the rows;
// so does the int32 SIMD method for triangles one vector wide (raster-inl.h NarrowRowSpans)
// on every compiled target.
#include "backend.hpp"
#include "span.hpp"

#include "shadeproof/fast/fast_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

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

// Small triangles (snapped extents up to a little over 2¹⁴, the method's limit), cropped to
// boxes up to a little wider than a vector: where a target's NarrowRowSpans takes the
// triangle, its spans are row_span's on every row; it refuses exactly the triangles over its
// limits.
TEST(NarrowRowSpans, EqualRowSpanOnEveryTarget) {
  for (const Target target : supported_targets()) {
    const Backend* backend = backend_for(target);
    ASSERT_NE(backend, nullptr) << target_name(target);
    const int lanes = static_cast<int>(backend->lanes);
    std::mt19937 rng(11);
    std::uniform_int_distribution<std::int32_t> origin(-2000, 40000), snap(0, 3);
    std::uniform_int_distribution<std::int32_t> extent(0, (1 << 14) + 600);
    std::size_t taken = 0, rows = 0, nonempty = 0;
    std::vector<SpanRow> out;
    for (int n = 0; n < 20000; ++n) {
      std::int32_t X[3], Y[3];
      const std::int32_t x0 = origin(rng), y0 = origin(rng);
      // Mostly a few pixels across (the method's case), sometimes up to its limit and over.
      const std::int32_t w = n % 4 == 0 ? extent(rng) : extent(rng) % (256 * (lanes + 2));
      const std::int32_t h = n % 4 == 1 ? extent(rng) : extent(rng) % (256 * (lanes + 2));
      std::uniform_int_distribution<std::int32_t> dx(0, w), dy(0, h);
      for (int i = 0; i < 3; ++i) {
        X[i] = x0 + dx(rng), Y[i] = y0 + dy(rng);
        if (snap(rng) == 0) X[i] = X[i] / 256 * 256 + 128;  // edges through pixel centres
        if (snap(rng) == 0) Y[i] = Y[i] / 256 * 256 + 128;
      }
      if (snap(rng) == 0) Y[1] = Y[0];  // horizontal and vertical edges
      if (snap(rng) == 0) X[2] = X[1];
      const Triangle t = oriented(X, Y);
      const int ya = std::min({Y[0], Y[1], Y[2]}) / 256 - 1 + n % 2;
      const int yb = std::max({Y[0], Y[1], Y[2]}) / 256 + 1 - n % 3;
      // The triangle's own box, or (every other triangle) a crop of it at most a vector wide,
      // as a tile's edge cuts it.
      const int xa = std::min({X[0], X[1], X[2]}) / 256 - 1 + n % 3;
      const int xb = n % 2 == 0 ? xa + n / 2 % lanes
                                : std::max({xa, std::max({X[0], X[1], X[2]}) / 256 + 1 - n % 3});
      if (ya > yb) continue;
      out.assign(static_cast<std::size_t>(yb - ya + 1), SpanRow{});
      const int count = backend->narrow_row_spans(t, ya, yb, xa, xb, out.data());
      const auto [min_x, max_x] = std::minmax({t.X[0], t.X[1], t.X[2]});
      const auto [min_y, max_y] = std::minmax({t.Y[0], t.Y[1], t.Y[2]});
      const bool narrow = xb - xa < lanes && max_x - min_x < (1 << 14) && max_y - min_y < (1 << 14);
      ASSERT_EQ(count >= 0, narrow) << backend->name << " triangle " << n;
      if (!narrow) continue;
      ++taken;
      int k = 0;
      for (int y = ya; y <= yb; ++y, ++rows) {
        int lo = 0, hi = 0;
        if (!row_span(t, y, xa, xb, lo, hi)) continue;
        ++nonempty;
        ASSERT_LT(k, count) << backend->name << " triangle " << n << " row " << y;
        const SpanRow& got = out[static_cast<std::size_t>(k++)];
        ASSERT_EQ(got.y, y) << backend->name << " triangle " << n;
        ASSERT_EQ(got.lo, lo) << backend->name << " triangle " << n << " row " << y;
        ASSERT_EQ(got.hi, hi) << backend->name << " triangle " << n << " row " << y;
      }
      ASSERT_EQ(k, count) << backend->name << " triangle " << n << ": spans row_span lacks";
    }
    // Many triangles went through the method, and thousands of real spans were compared
    // (measured: 4963 on the scalar target, whose vector is one pixel wide, 23018 on 4 lanes).
    EXPECT_GT(taken, 8000u) << backend->name;
    EXPECT_GT(nonempty, 3000u) << backend->name;
  }
}

}  // namespace
}  // namespace shadeproof::fast::detail
