// Bvh (bvh.hpp): median split on the longest axis of the centroids, leaves of ≤ 4.
#include "bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadeproof::reference {

void Box::extend(const std::array<double, 3>& p) {
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::min(lo[a], p[a]);
    hi[a] = std::max(hi[a], p[a]);
  }
}

void Box::extend(const Box& b) {
  extend(b.lo);
  extend(b.hi);
}

void Box::widen() {
  for (int a = 0; a < 3; ++a) {
    const double margin = 1e-9 * (std::abs(lo[a]) + std::abs(hi[a]) + 1.0);
    lo[a] -= margin;
    hi[a] += margin;
  }
}

Bvh::Bvh(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  order_.resize(boxes_.size());
  for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (!order_.empty()) build(0, static_cast<std::uint32_t>(order_.size()));
}

std::uint32_t Bvh::build(std::uint32_t first, std::uint32_t count) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Box box, centroids;
  for (std::uint32_t i = first; i < first + count; ++i) {
    const Box& b = boxes_[order_[i]];
    box.extend(b);
    centroids.extend(std::array<double, 3>{(b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2,
                                           (b.lo[2] + b.hi[2]) / 2});
  }
  nodes_[index].box = box;
  if (count <= 4) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (centroids.hi[a] - centroids.lo[a] > centroids.hi[axis] - centroids.lo[axis]) axis = a;
  const std::uint32_t half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count, [&](std::uint32_t x, std::uint32_t y) {
                     const double cx = boxes_[x].lo[axis] + boxes_[x].hi[axis];
                     const double cy = boxes_[y].lo[axis] + boxes_[y].hi[axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  const std::uint32_t left = build(first, half);
  const std::uint32_t right = build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

namespace {

// The slab test: the entry distance of the ray into the box, or +inf when it misses.
double entry(const Box& b, const std::array<double, 3>& o, const std::array<double, 3>& d) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double tn = (b.lo[a] - o[a]) / d[a], tf = (b.hi[a] - o[a]) / d[a];
    if (tn > tf) std::swap(tn, tf);
    t0 = std::max(t0, tn);
    t1 = std::min(t1, tf);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

}  // namespace

void Bvh::candidates(const std::array<double, 3>& o, const std::array<double, 3>& d,
                     const std::function<double()>& max_t,
                     const std::function<void(std::uint32_t)>& visit) const {
  if (nodes_.empty()) return;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const double t = entry(node.box, o, d);
    const double limit = max_t();
    if (t == std::numeric_limits<double>::infinity() || t > limit * (1 + 1e-9) + 1e-9) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) visit(order_[i]);
    } else if (top + 2 <= 128) {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
}

}  // namespace shadeproof::reference
