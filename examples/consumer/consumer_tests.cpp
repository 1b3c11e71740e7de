// Your formulas held to the truth in your own GoogleTest (shadeproof/testing.hpp): a careful
// and a deliberately naive float implementation of two lecture formulas. The naive ones'
// failures are caught here (EXPECT_NONFATAL_FAILURE) so that this example passes while it
// shows what shadeproof reports; in your tests, EXPECT_FORMULA_ULP alone.
#include <shadeproof/testing.hpp>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

namespace {

using V3 = std::array<float, 3>;

// Blinn's specular term max(N·H, 0)^n.
float naive_blinn(const V3& N, const V3& H, float n) {
  return std::pow(std::max(N[0] * H[0] + N[1] * H[1] + N[2] * H[2], 0.0f), n);
}
float careful_blinn(const V3& N, const V3& H, float n) {
  const double d = double(N[0]) * double(H[0]) + double(N[1]) * double(H[1]) +
                   double(N[2]) * double(H[2]);
  return n == 0 ? 1.0f : static_cast<float>(std::pow(std::max(d, 0.0), double(n)));
}
// Attenuation 1/(k0 + k1·d + k2·d²), in float: d² overflows for d beyond 1.8e19.
float naive_attenuation(float d, float k0, float k1, float k2) {
  return 1.0f / (k0 + k1 * d + k2 * d * d);
}

const V3 kN = {0.6f, 0.0f, 0.8f};
const V3 kH = {0.6f, 0.0141f, 0.7999f};

TEST(MyShading, CarefulBlinnIsWithinOneUlp) {
  EXPECT_FORMULA_ULP(blinn_specular, careful_blinn, {kN, kH, 10000.0f}, 1);
  EXPECT_FORMULA_ULP_STIFF(blinn_specular, careful_blinn, 2);
}

// What shadeproof says of the naive forms, printed for you to read.
TEST(MyShading, WhatTheNaiveFormsGet) {
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter capture(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    EXPECT_FORMULA_ULP(blinn_specular, naive_blinn, {kN, kH, 10000.0f}, 4);
    EXPECT_FORMULA_ULP_STIFF(attenuation_polynomial, naive_attenuation, 4);
  }
  ASSERT_EQ(failures.size(), 2);
  for (int i = 0; i < failures.size(); ++i)
    std::cout << "shadeproof reports:\n" << failures.GetTestPartResult(i).message() << "\n\n";
}

}  // namespace
