// Distance between two float32 values in units in the last place (ULP), and bits of error.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

namespace shadeproof::compare {

// Position of a float in the ordered list of all non-NaN floats, −0 and +0 sharing 0:
//   ord(x) = bits(x) for x ≥ +0, −(bits(x) with the sign cleared) for x ≤ −0.
// Consecutive floats (including FLT_MAX and +inf, and the two smallest subnormals of opposite
// sign around zero) have consecutive positions. Undefined for NaN (callers check first).
constexpr std::int64_t ordered_position(float x) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const auto magnitude = static_cast<std::int64_t>(bits & 0x7FFFFFFFu);
  return (bits & 0x80000000u) != 0 ? -magnitude : magnitude;
}

// ULP distance |ord(a) − ord(b)|: 0 exactly when a == b (so ±0 are equal), 1 for adjacent
// floats, 2 for the smallest subnormals −d and +d. Empty when a or b is NaN: NaN is never
// equal to anything, itself included, and is counted apart by the caller. Exact (64-bit).
constexpr std::optional<std::uint64_t> ulp_distance(float a, float b) {
  if (a != a || b != b) return std::nullopt;
  const std::int64_t d = ordered_position(a) - ordered_position(b);
  return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

// Bits of error, log2(1 + ulps) (Herbie's measure): 0 for equal values, 1 for one ulp, about
// the number of wrong low-order bits otherwise; at most log2(1 + 2·0x7F800000) ≈ 32.
inline double bits_of_error(std::uint64_t ulps) {
  return std::log2(1.0 + static_cast<double>(ulps));
}

}  // namespace shadeproof::compare
