// Snapped screen positions, exact integer edge functions and the top-left rule
// (docs/conventions.md, "Raster visibility", steps 4–7). Integers only: no scalar type.
#pragma once

#include <array>
#include <cstdint>

namespace shadeproof::reference {

// Snapping keeps 8 sub-pixel bits: one pixel is 256 units.
inline constexpr std::int64_t kSubpixel = 256;
// A vertex with |X| or |Y| ≥ 2²⁴ after snapping is outside the guard band; inside it every
// edge-function product stays below 2⁵⁰, so every integer below is exact in int64 and in a
// double.
inline constexpr std::int64_t kGuardBand = std::int64_t{1} << 24;

struct SnappedVertex {
  std::int64_t X = 0;
  std::int64_t Y = 0;
};

// The pixel centre of pixel (x, y) in snapped units: P = (256x + 128, 256y + 128).
constexpr SnappedVertex pixel_centre(int x, int y) {
  return {kSubpixel * x + kSubpixel / 2, kSubpixel * y + kSubpixel / 2};
}

// A = (X1−X0)(Y2−Y0) − (X2−X0)(Y1−Y0): the doubled signed area in snapped units. With y down,
// A < 0 is counter-clockwise as the image is viewed.
constexpr std::int64_t signed_area(const SnappedVertex& v0, const SnappedVertex& v1,
                                   const SnappedVertex& v2) {
  return (v1.X - v0.X) * (v2.Y - v0.Y) - (v2.X - v0.X) * (v1.Y - v0.Y);
}

// E_ij(P) = (Xj − Xi)(Py − Yi) − (Yj − Yi)(Px − Xi), exact (|E| < 2⁵⁰ inside the guard band).
constexpr std::int64_t edge_function(const SnappedVertex& vi, const SnappedVertex& vj,
                                     const SnappedVertex& p) {
  return (vj.X - vi.X) * (p.Y - vi.Y) - (vj.Y - vi.Y) * (p.X - vi.X);
}

// The top-left rule for an edge i → j of a triangle with A < 0: a top edge is horizontal with
// the triangle below it (Yj == Yi and Xj < Xi), a left edge goes down the image (Yj > Yi).
constexpr bool is_top_left(const SnappedVertex& vi, const SnappedVertex& vj) {
  return (vj.Y == vi.Y && vj.X < vi.X) || vj.Y > vi.Y;
}

// The three edge functions of an oriented (A < 0) triangle at one point, in the order the
// barycentrics use them: e[0] = E_12 (weight of v0), e[1] = E_20 (v1), e[2] = E_01 (v2).
struct EdgeValues {
  std::array<std::int64_t, 3> e{};
};

// An oriented triangle's edges, with the top-left bias decided once per edge.
class EdgeSetup {
 public:
  // `v` must satisfy signed_area(v[0], v[1], v[2]) < 0.
  explicit EdgeSetup(const std::array<SnappedVertex, 3>& v);

  EdgeValues at(const SnappedVertex& p) const;
  // Inside when for every edge E < 0, or E = 0 and the edge is top-left.
  bool inside(const EdgeValues& values) const;

 private:
  std::array<SnappedVertex, 3> v_;
  std::array<bool, 3> top_left_{};  // for the edges 1→2, 2→0, 0→1
};

}  // namespace shadeproof::reference
