// --certify (certify.hpp).
#include "certify.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace shadeproof::reference {

std::vector<std::uint8_t> certify_mask(std::size_t pixels, std::uint64_t samples) {
  std::vector<std::uint8_t> mask(pixels, 0);
  if (samples == 0) return mask;
  const std::uint64_t k = pixels <= samples ? 1 : (pixels + samples - 1) / samples;
  for (std::size_t i = 0; i < pixels; i += k) mask[i] = 1;
  return mask;
}

namespace {

// The position of a float in the ordered list of floats, −0 and +0 both at 0.
std::int64_t ordered(float f) {
  const auto bits = std::bit_cast<std::uint32_t>(f);
  const auto magnitude = static_cast<std::int64_t>(bits & 0x7fffffffu);
  return (bits & 0x80000000u) != 0 ? -magnitude : magnitude;
}

}  // namespace

double ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b))
    return std::isnan(a) && std::isnan(b) ? 0.0 : std::numeric_limits<double>::infinity();
  return static_cast<double>(std::abs(ordered(a) - ordered(b)));
}

int agreeing_bits(float a, float b) {
  const double ulps = ulp_distance(a, b);
  if (ulps == 0.0) return 24;
  if (std::isinf(ulps)) return 0;
  return std::max(0, static_cast<int>(std::floor(24.0 - std::log2(1.0 + ulps))));
}

CertifyResult compare_certified(const model::Image& image, const model::Image& check,
                                const std::vector<std::uint8_t>& mask) {
  CertifyResult result;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    ++result.pixels;
    int bits = std::min({agreeing_bits(image.r[i], check.r[i]),
                         agreeing_bits(image.g[i], check.g[i]),
                         agreeing_bits(image.b[i], check.b[i]),
                         agreeing_bits(image.depth[i], check.depth[i])});
    if (image.id[i] != check.id[i] || image.coverage[i] != check.coverage[i]) bits = 0;
    if (bits < 24) ++result.mismatches;
    result.min_agreeing_bits = std::min(result.min_agreeing_bits, bits);
  }
  return result;
}

}  // namespace shadeproof::reference
