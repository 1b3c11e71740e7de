// to_float rounds once, to nearest with ties to even, from every scalar type: random
// doubles, exact halfway cases and values just beside them (where rounding through double
// would go wrong), subnormals, overflow, zeros and NaN.
#include "test_support.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace shadeproof::formulas::testing {
namespace {

template <class S>
class ToFloat : public ScalarTest<S> {};
TYPED_TEST_SUITE(ToFloat, AllScalars, ScalarName);

::testing::AssertionResult same_float(float a, float b) {
  if (std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) ||
      (std::isnan(a) && std::isnan(b)))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hexfloat << a << " != " << b;
}

// The even one of two adjacent floats (its last significand bit is 0).
float even_of(float a, float b) { return (std::bit_cast<std::uint32_t>(a) & 1u) == 0 ? a : b; }

TYPED_TEST(ToFloat, DoublesRoundAsTheHardwareDoes) {
  using S = TypeParam;
  Inputs in(0x5eed0005);
  for (int i = 0; i < 4000; ++i) {
    // Random bit patterns with exponents over the whole float range and beyond.
    const std::uint64_t r = in.bits();
    const int e = static_cast<int>(r % 320) - 170;
    const double d = std::ldexp(1.0 + static_cast<double>(r >> 12) * 0x1.0p-52, e) *
                     ((r & 0x800) ? -1.0 : 1.0);
    ASSERT_TRUE(same_float(to_float(from_double<S>(d)), static_cast<float>(d))) << std::hexfloat << d;
  }
}

TYPED_TEST(ToFloat, TiesGoToEvenAndNeighboursOfTiesGoToTheirSide) {
  using S = TypeParam;
  using std::ldexp;
  Inputs in(0x5eed0006);
  const int bits = significand_bits<S>();
  for (int i = 0; i < 2000; ++i) {
    // A float f (normal or subnormal) and the next one up; their midpoint is a double.
    const std::uint32_t pattern = static_cast<std::uint32_t>(in.bits() % 0x7f7fffffu);
    const float f = std::bit_cast<float>(pattern);
    const float up = std::nextafter(f, std::numeric_limits<float>::infinity());
    const double mid = (static_cast<double>(f) + static_cast<double>(up)) / 2;
    ASSERT_TRUE(same_float(to_float(from_double<S>(mid)), even_of(f, up))) << std::hexfloat << f;
    ASSERT_TRUE(same_float(to_float(from_double<S>(-mid)), -even_of(f, up)));
    if (bits > 53) {
      // mid·(1 ± 2^−(p−30)): not a double; rounding it to double first would land on mid.
      const S delta = ldexp(from_double<S>(mid), -(bits - 30));
      ASSERT_TRUE(same_float(to_float(S(from_double<S>(mid) + delta)), up)) << std::hexfloat << f;
      ASSERT_TRUE(same_float(to_float(S(from_double<S>(mid) - delta)), f)) << std::hexfloat << f;
    }
  }
}

TYPED_TEST(ToFloat, SubnormalsOverflowZerosAndNaN) {
  using S = TypeParam;
  using std::ldexp;
  const float inf = std::numeric_limits<float>::infinity();
  const float max = std::numeric_limits<float>::max();
  const float tiny = std::numeric_limits<float>::denorm_min();  // 2^−149
  // 2^−150 is the tie between 0 and 2^−149: even is 0. Just above it: 2^−149.
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.0p-150)), 0.0f));
  EXPECT_TRUE(same_float(to_float(from_double<S>(-0x1.0p-150)), -0.0f));
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.0000000000001p-150)), tiny));
  // 3·2^−150 is the tie between 2^−149 and 2^−148: even is 2^−148.
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.8p-149)), 0x1.0p-148f));
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.0p-200)), 0.0f));
  // The largest subnormal and the smallest normal.
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.fffffcp-127)), 0x1.fffffcp-127f));
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.0p-126)), 0x1.0p-126f));
  // 2^128(1 − 2^−25), the tie between FLT_MAX and 2^128, overflows; just below it does not.
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.ffffffp127)), inf));
  EXPECT_TRUE(same_float(to_float(from_double<S>(-0x1.ffffffp127)), -inf));
  EXPECT_TRUE(same_float(to_float(from_double<S>(0x1.fffffefffffffp127)), max));
  EXPECT_TRUE(same_float(to_float(from_double<S>(1e300)), inf));
  EXPECT_TRUE(same_float(to_float(from_double<S>(max)), max));
  EXPECT_TRUE(same_float(to_float(std::numeric_limits<S>::infinity()), inf));
  EXPECT_TRUE(same_float(to_float(S(-std::numeric_limits<S>::infinity())), -inf));
  if (significand_bits<S>() > 53) {
    // Beyond double's exponent range.
    EXPECT_TRUE(same_float(to_float(ldexp(S(1), 2000)), inf));
    EXPECT_TRUE(same_float(to_float(ldexp(S(1), -2000)), 0.0f));
  }
  EXPECT_TRUE(same_float(to_float(S(0)), 0.0f));
  EXPECT_TRUE(same_float(to_float(from_double<S>(-0.0)), -0.0f));
  EXPECT_TRUE(std::isnan(to_float(std::numeric_limits<S>::quiet_NaN())));
  // The vector form rounds each component.
  const Eigen::Vector3f v = to_float(vec<S>(0.1, -0x1.0p-150, 0x1.ffffffp127));
  EXPECT_TRUE(same_float(v.x(), 0.1f) && same_float(v.y(), -0.0f) && same_float(v.z(), inf));
}

}  // namespace
}  // namespace shadeproof::formulas::testing
