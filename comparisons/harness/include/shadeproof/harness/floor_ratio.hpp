// The floor ratio: a float32 renderer's error against the truth measured in units of what
// its float32 inputs alone cost (the error of the reference fed the same inputs rounded to
// float32), plus a few ulps for the rounding of the stored result.
#pragma once

#include "shadeproof/model/image.hpp"

#include <cstdint>

namespace shadeproof::harness {

struct FloorRatio {
  double max = 0.0;              // the worst ratio; +inf for a NaN or infinite error
  int x = -1, y = -1;            // its pixel (-1: none compared)
  int channel = -1;              // 0 R, 1 G, 2 B
  float a = 0, truth = 0, floor = 0;  // the three values there
  std::uint64_t over_pixels = 0;      // pixels with some channel over max_ratio
  std::uint64_t compared_pixels = 0;  // pixels covered by the same primitive in a and truth
};

// Per pixel covered by the same primitive in `a` and `truth` (coverage > 0 and equal ids, as
// the comparison library compares colours) and per channel:
//   e = |a − t|,  f = |floor − t|,  r = e / (k·f + u·ulp₃₂(t)),
// t the truth value, ulp₃₂(t) the spacing of float32 at |t| (nextafter(|t|, ∞) − |t|, never 0,
// so the ratio is finite whenever e is). e = 0 gives r = 0. A NaN in a or t, or an infinity
// not matched exactly, gives r = +inf. The floor's coverage is not consulted: its value is
// the reference on rounded inputs wherever it lands, as the fast path's agreement test takes it.
// Differences of floats are formed in double (exact unless the exponents are far apart), the
// ratio in double: its own error is far below any bound it is compared with.
// The first worst value in scan order (y, then x, then channel) is reported. Sizes must match
// (the caller checks).
FloorRatio floor_ratio(const model::Image& truth, const model::Image& a,
                       const model::Image& floor, double k, double u, double max_ratio);

}  // namespace shadeproof::harness
