// A specular exponent n as the shading kernel raises to it (PowOneMinus), prepared once per
// draw rather than once per vector of points.
#pragma once

#include <cmath>
#include <cstdint>

namespace shadeproof::fast::detail {

// The largest exponent raised by squaring: integer n in [1, 2²⁰] (20 squarings at most; the
// suite's shininesses are integers, up to 10⁵).
inline constexpr float kMaxSquaringExponent = 1048576.0f;

// The fast mode squares in float below this exponent (≤ (k − 1)u more relative error than in
// double, so ≤ 2⁻¹³ here, and the result's error from δ's rounding is ~k·u anyway), in double
// from it on (at k = 10⁴ float would add ~2·10⁴ ulp).
inline constexpr std::uint32_t kFloatSquaringLimit = 1024;

// n; k = n where n is an integer in [1, 2²⁰] (raised by squaring), else 0; and, for the fast
// mode's squaring in float (k < kFloatSquaringLimit), the floor x₀ ≥ 2^(−120/k) at or below
// which xᵏ < 2⁻¹²⁰ is given as 0: above it every partial power xʲ, j ≤ k, is at least
// xᵏ > 2⁻¹²⁰ (less its rounding, ≤ 2⁻⁴ relative for k ≤ 2²⁰), a normal float, so no product
// is a slow subnormal assist.
struct Exponent {
  float n = 1;
  std::uint32_t k = 1;
  float floor = 0;
};

inline Exponent prepare_exponent(float n) {
  Exponent e;
  e.n = n;
  e.k = 0;
  if (n >= 1.0f && n <= kMaxSquaringExponent) {
    const auto k = static_cast<std::uint32_t>(n);
    if (static_cast<float>(k) == n) e.k = k;
  }
  if (e.k != 0) {
    // Rounded up, so that x > floor implies x ≥ 2^(−120/k) for the float x.
    const double x0 = std::exp2(-120.0 / e.k);
    e.floor = std::nextafter(static_cast<float>(x0), 1.0f);
  }
  return e;
}

}  // namespace shadeproof::fast::detail
