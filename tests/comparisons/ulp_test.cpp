// ULP distance and bits of error at their edge cases.
#include "shadeproof/compare/ulp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using shadeproof::compare::bits_of_error;
using shadeproof::compare::ulp_distance;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kDenormMin = std::numeric_limits<float>::denorm_min();

TEST(UlpDistance, SignedZerosAreEqual) {
  EXPECT_EQ(ulp_distance(0.0f, -0.0f), 0u);
  EXPECT_EQ(ulp_distance(-0.0f, 0.0f), 0u);
  EXPECT_EQ(ulp_distance(1.5f, 1.5f), 0u);
}

TEST(UlpDistance, AdjacentFloatsAreOneApart) {
  EXPECT_EQ(ulp_distance(1.0f, std::nextafter(1.0f, 2.0f)), 1u);
  EXPECT_EQ(ulp_distance(1.0f, std::nextafter(1.0f, 0.0f)), 1u);  // across a binade edge
  EXPECT_EQ(ulp_distance(-1.0f, std::nextafter(-1.0f, -2.0f)), 1u);
  EXPECT_EQ(ulp_distance(std::numeric_limits<float>::max(), kInf), 1u);
  EXPECT_EQ(ulp_distance(std::numeric_limits<float>::min(),
                         std::nextafter(std::numeric_limits<float>::min(), 0.0f)),
            1u);  // normal to subnormal
}

TEST(UlpDistance, CountsAcrossZero) {
  EXPECT_EQ(ulp_distance(-kDenormMin, kDenormMin), 2u);
  EXPECT_EQ(ulp_distance(-kDenormMin, 0.0f), 1u);
  EXPECT_EQ(ulp_distance(kDenormMin, -0.0f), 1u);
  // −1 and +1: each is 0x3F800000 positions from zero.
  EXPECT_EQ(ulp_distance(-1.0f, 1.0f), 2u * 0x3F800000u);
}

TEST(UlpDistance, BinadeWidthIsTwoToTheTwentyThree) {
  EXPECT_EQ(ulp_distance(1.0f, 2.0f), 1u << 23);
  EXPECT_EQ(ulp_distance(2.0f, 1.0f), 1u << 23);  // symmetric
  EXPECT_EQ(ulp_distance(0.5f, 0.75f), 1u << 22);
}

TEST(UlpDistance, InfinitiesAreFloats) {
  EXPECT_EQ(ulp_distance(kInf, kInf), 0u);
  EXPECT_EQ(ulp_distance(-kInf, -kInf), 0u);
  EXPECT_EQ(ulp_distance(-kInf, kInf), 2ull * 0x7F800000ull);
}

TEST(UlpDistance, NaNIsNeverEqual) {
  EXPECT_FALSE(ulp_distance(kNaN, kNaN).has_value());
  EXPECT_FALSE(ulp_distance(kNaN, 1.0f).has_value());
  EXPECT_FALSE(ulp_distance(0.0f, -kNaN).has_value());
  EXPECT_FALSE(ulp_distance(kInf, kNaN).has_value());
}

TEST(BitsOfError, IsLogTwoOfOnePlusUlps) {
  EXPECT_EQ(bits_of_error(0), 0.0);
  EXPECT_EQ(bits_of_error(1), 1.0);
  EXPECT_EQ(bits_of_error(3), 2.0);
  EXPECT_EQ(bits_of_error(1023), 10.0);
  EXPECT_NEAR(bits_of_error(2ull * 0x7F800000ull), 31.99, 0.01);
}

}  // namespace
