// --certify: a deterministic pixel sample re-rendered at twice the precision and compared
// value by value in float32.
#pragma once

#include "shadeproof/model/image.hpp"

#include <cstdint>
#include <vector>

namespace shadeproof::reference {

// Every k-th pixel (k = ⌈pixels/samples⌉, starting at pixel 0); every pixel of an image with
// no more pixels than `samples`.
std::vector<std::uint8_t> certify_mask(std::size_t pixels, std::uint64_t samples);

// The distance of two float32 values in units in the last place: the difference of their
// positions in the ordered list of floats (±0 equal; a NaN is at infinite distance from
// anything but a NaN).
double ulp_distance(float a, float b);

// Bits that agree between two float32 values: 24 − log2(1 + ulps), 24 when equal, ≥ 0.
int agreeing_bits(float a, float b);

struct CertifyResult {
  std::uint64_t pixels = 0;
  std::uint64_t mismatches = 0;  // pixels where any stored value differs
  int min_agreeing_bits = 24;
};

// Compares `image` (precision p) with `check` (2p) on the masked pixels: R, G, B and depth by
// agreeing bits, coverage and id by equality (a differing id counts 0 agreeing bits).
CertifyResult compare_certified(const model::Image& image, const model::Image& check,
                                const std::vector<std::uint8_t>& mask);

}  // namespace shadeproof::reference
