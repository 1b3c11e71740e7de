// A bounding volume hierarchy in double precision, used only to find *candidate* primitives
// for a ray: boxes are widened so that every primitive the exact test in S would hit is among
// the candidates. The hit itself is always decided in S (raycast.hpp), so the hierarchy does
// not change any pixel.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace shadeproof::reference {

struct Box {
  std::array<double, 3> lo{1e300, 1e300, 1e300};
  std::array<double, 3> hi{-1e300, -1e300, -1e300};
  void extend(const std::array<double, 3>& p);
  void extend(const Box& b);
  // Widens by a relative and absolute margin far above the rounding of S → double.
  void widen();
};

class Bvh {
 public:
  // One box per primitive, indexed 0..n−1.
  explicit Bvh(std::vector<Box> boxes);
  // Calls visit(i) for every primitive whose box the ray o + t·d, t ≥ 0, passes through (in
  // no particular order; callers keep the nearest hit by (t, id), which is order-free).
  // `max_t` returns the current nearest hit distance (or +inf) to prune farther boxes.
  void candidates(const std::array<double, 3>& o, const std::array<double, 3>& d,
                  const std::function<double()>& max_t,
                  const std::function<void(std::uint32_t)>& visit) const;

 private:
  struct Node {
    Box box;
    std::uint32_t first = 0, count = 0;  // leaf: primitives order_[first, first + count)
    std::uint32_t left = 0, right = 0;   // inner: children
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);

  std::vector<Box> boxes_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace shadeproof::reference
