// The exact pixel span of a set-up triangle on one pixel row, from the snapped integers.
// Plain C++: 64-bit integer arithmetic, no rounding anywhere, so coverage is exact.
#pragma once

#include "faults.hpp"
#include "frame.hpp"

#include <algorithm>
#include <cstdint>

namespace shadeproof::fast::detail {

// Edge e = (i → j) as a plane over pixel indices: E_ij(P) = (Xj − Xi)(Py − Yi) − (Yj − Yi)(Px − Xi)
// with P = (256x + 128, 256y + 128), i.e. E = −256·dY·x + 256·dX·y + dX(128 − Yi) − dY(128 − Xi).
// Integers below 2^53, so every coefficient is exact. Of the snapped corners X[3], Y[3]
// (any integer type), or of a set-up triangle's.
template <class Int>
Plane edge_plane(const Int (&X)[3], const Int (&Y)[3], int e) {
  const int i = e, j = e == 2 ? 0 : e + 1;
  const std::int64_t dX = std::int64_t{X[j]} - X[i], dY = std::int64_t{Y[j]} - Y[i];
  return {static_cast<double>(-256 * dY), static_cast<double>(256 * dX),
          static_cast<double>(dX * (128 - std::int64_t{Y[i]}) - dY * (128 - std::int64_t{X[i]}))};
}
inline Plane edge_plane(const Triangle& t, int e) { return edge_plane(t.X, t.Y, e); }

// The screen barycentric b_i = E_jk/A (j, k the other two vertices in order), A the doubled
// area of the oriented triangle (A < 0, exact): one division per coefficient, correctly
// rounded.
inline Plane screen_barycentric(const Triangle& t, int i) {
  const std::int64_t area = (std::int64_t{t.X[1]} - t.X[0]) * (std::int64_t{t.Y[2]} - t.Y[0]) -
                            (std::int64_t{t.X[2]} - t.X[0]) * (std::int64_t{t.Y[1]} - t.Y[0]);
  const double a = static_cast<double>(area);
  const Plane e = edge_plane(t, i == 2 ? 0 : i + 1);
  return {e.ax / a, e.ay / a, e.c / a};
}

// The depth plane Σ b_i/w_i = 1/w, summed in the order i = 0, 1, 2.
inline Plane depth_plane(const Triangle& t) {
  Plane sum;
  for (const Plane& q : t.q) {
    sum.ax += q.ax;
    sum.ay += q.ay;
    sum.c += q.c;
  }
  return sum;
}

// ⌊a/b⌋ for b > 0.
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// The pixels x in [lo, hi] of row y whose centre P = (256x + 128, 256y + 128) is inside:
// for every edge (i → j), E_ij(P) < 0, or E_ij(P) = 0 on a top-left edge. On a row,
// E(x) = K − 256·dY·x with K = dX(Py − Yi) − dY(128 − Xi), and the test E ≤ t (t = 0 on a
// top-left edge, −1 otherwise) bounds x from one side: x ≥ ⌈(K − t)/(256 dY)⌉ for dY > 0,
// x ≤ ⌊(t − K)/(−256 dY)⌋ for dY < 0, all or nothing for dY = 0. Returns false when empty.
// E is monotone along the row, so on a short range (tiny triangles, tile edges) stepping x
// to the bound gives the same pixels without the 64-bit divisions.
inline constexpr std::int64_t kScanWidth = 8;

// Edge e on the row of pixel-centre ordinate py: dX, dY, the threshold t and K as above.
struct RowEdge {
  std::int64_t dX, dY, t, K;
};
inline RowEdge row_edge(const Triangle& tri, int e, std::int64_t py) {
  const int i = e, j = e == 2 ? 0 : e + 1;
  const std::int64_t dX = std::int64_t{tri.X[j]} - tri.X[i];
  const std::int64_t dY = std::int64_t{tri.Y[j]} - tri.Y[i];
  std::int64_t t = (tri.top_left >> e) & 1 ? 0 : -1;
  if (SHADEPROOF_FAULT(kFillRuleRightEdge) && dY < 0) t = 0;  // right edge's −1 bias lost
  return {dX, dY, t, dX * (py - tri.Y[i]) - dY * (128 - std::int64_t{tri.X[i]})};
}

inline bool row_span(const Triangle& tri, int y, int x_min, int x_max, int& lo, int& hi) {
  std::int64_t l = x_min, h = x_max;
  const std::int64_t py = 256 * static_cast<std::int64_t>(y) + 128;
  for (int e = 0; e < 3; ++e) {
    const auto [dX, dY, t, K] = row_edge(tri, e, py);
    if (dY == 0) {
      if (K > t) return false;
    } else if (h - l < kScanWidth) {  // a few pixels: step to the bound, E(x) = K − 256·dY·x
      if (dY > 0) {
        while (l <= h && K - 256 * dY * l > t) ++l;
      } else {
        while (h >= l && K - 256 * dY * h > t) --h;
      }
    } else if (dY > 0) {
      l = std::max(l, -floor_div(t - K, 256 * dY));  // ⌈(K − t)/(256 dY)⌉
    } else {
      h = std::min(h, floor_div(t - K, -256 * dY));
    }
    if (l > h) return false;
  }
  lo = static_cast<int>(l);
  hi = static_cast<int>(h);
  return true;
}

// row_span for the consecutive rows of a triangle in a range [x_min, x_max]: the same spans,
// each edge's bound carried from row to row exactly instead of divided anew. The bound of edge
// e on row y is ⌊N/D⌋ (an upper bound for dY < 0) or −⌊N/D⌋ (a lower one for dY > 0),
// N = t − K, D = 256|dY|, and from one row to the next N changes by −256·dX: kept as quotient
// q and remainder r in [0, D), the step −256·dX = D·q_step + r_step split once. dY = 0 edges
// keep K itself (all or nothing). Two 64-bit divisions per edge once, then none per row: for
// a triangle with more than a few rows in the tile.
class RowSpans {
 public:
  RowSpans(const Triangle& tri, int y_first, int x_min, int x_max)
      : x_min_(x_min), x_max_(x_max) {
    const std::int64_t py = 256 * static_cast<std::int64_t>(y_first) + 128;
    for (int e = 0; e < 3; ++e) {
      const auto [dX, dY, t, K] = row_edge(tri, e, py);
      Edge& edge = edges_[e];
      edge.sign = dY > 0 ? 1 : dY < 0 ? -1 : 0;
      if (edge.sign == 0) {
        edge.q = K - t;  // empty row where K > t
        edge.q_step = 256 * dX;
        continue;
      }
      edge.D = 256 * (dY > 0 ? dY : -dY);
      edge.q = floor_div(t - K, edge.D);
      edge.r = (t - K) - edge.q * edge.D;
      edge.q_step = floor_div(-256 * dX, edge.D);
      edge.r_step = -256 * dX - edge.q_step * edge.D;
    }
  }

  // The span of the current row (false when empty), then on to the next row.
  bool next(int& lo, int& hi) {
    std::int64_t l = x_min_, h = x_max_;
    bool empty = false;
    for (Edge& e : edges_) {
      if (e.sign == 0) {
        empty = empty || e.q > 0;
        e.q += e.q_step;
        continue;
      }
      if (e.sign > 0) l = std::max(l, -e.q);
      else h = std::min(h, e.q);
      e.r += e.r_step;
      const bool carry = e.r >= e.D;
      e.q += e.q_step + (carry ? 1 : 0);
      e.r -= carry ? e.D : 0;
    }
    if (empty || l > h) return false;
    lo = static_cast<int>(l);
    hi = static_cast<int>(h);
    return true;
  }

 private:
  struct Edge {
    int sign = 0;  // of dY
    std::int64_t q = 0, r = 0, D = 1, q_step = 0, r_step = 0;
  };
  Edge edges_[3];
  std::int64_t x_min_, x_max_;
};

}  // namespace shadeproof::fast::detail
