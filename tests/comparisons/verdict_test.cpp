// Thresholds and verdicts on constructed pairs (thresholds.hpp states the rules).
#include "compare_test_support.hpp"
#include "shadeproof/compare/comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace shadeproof;
using compare::Thresholds;
using compare::Verdict;
using test::flat_image;

// 10×10 of 0.5; B has an error of `error` in R of the first `count` pixels.
struct Pair {
  model::Image a = flat_image(10, 10, 0.5f, 0.5f, 0.5f);
  model::Image b = flat_image(10, 10, 0.5f, 0.5f, 0.5f);
  Pair(int count, float error) {
    for (int i = 0; i < count; ++i) b.r[static_cast<std::size_t>(i)] = 0.5f + error;
  }
  compare::Comparison run(const Thresholds& t) const { return compare::compare_images(a, b, t); }
};

TEST(Verdict, ErrorsWithinTheDefaultThresholdPass) {
  const Pair pair(100, 5e-7f);
  const auto c = pair.run(Thresholds{});
  EXPECT_EQ(c.colour.fail_pixels, 0u);
  EXPECT_EQ(c.verdict, Verdict::kPass);
  EXPECT_TRUE(c.reasons.empty());
}

TEST(Verdict, DefaultsFailOnAnyPixelOverOneMillionth) {
  const Pair pair(1, 1e-5f);
  const auto c = pair.run(Thresholds{});
  EXPECT_EQ(c.colour.fail_pixels, 1u);
  EXPECT_EQ(c.verdict, Verdict::kFailure);
  ASSERT_FALSE(c.reasons.empty());
}

TEST(Verdict, WarnsBetweenWarnAndFail) {
  Thresholds t;
  t.fail = 1e-3;
  t.warn = 1e-6;
  const auto c = Pair(1, 1e-5f).run(t);
  EXPECT_EQ(c.colour.fail_pixels, 0u);
  EXPECT_EQ(c.colour.warn_pixels, 1u);
  EXPECT_EQ(c.verdict, Verdict::kWarning);
  t.warn_percent = 1.0;  // 1 pixel of 100 is not more than 1%
  EXPECT_EQ(Pair(1, 1e-5f).run(t).verdict, Verdict::kPass);
  t.hard_warn = 5e-6;
  EXPECT_EQ(Pair(1, 1e-5f).run(t).verdict, Verdict::kWarning);
}

TEST(Verdict, FailPercentIsAStrictBound) {
  Thresholds t;
  t.fail_percent = 3.0;
  EXPECT_EQ(Pair(3, 1e-2f).run(t).verdict, Verdict::kWarning);  // 3 of 100 is not > 3%
  EXPECT_EQ(Pair(4, 1e-2f).run(t).verdict, Verdict::kFailure);
  t.fail_percent = 2.0;
  EXPECT_EQ(Pair(3, 1e-2f).run(t).verdict, Verdict::kFailure);
}

TEST(Verdict, HardFailFailsWithinThePercentage) {
  Thresholds t;
  t.fail_percent = 10.0;
  EXPECT_EQ(Pair(3, 1e-2f).run(t).verdict, Verdict::kWarning);
  t.hard_fail = 5e-3;
  const auto c = Pair(3, 1e-2f).run(t);
  EXPECT_EQ(c.verdict, Verdict::kFailure);
  ASSERT_EQ(c.reasons.size(), 1u);
  EXPECT_NE(c.reasons[0].find("hardfail"), std::string::npos) << c.reasons[0];
}

TEST(Verdict, AllowFailuresForgivesThatManyPixelsByAnyAmount) {
  Thresholds t;
  t.hard_fail = 1e-3;
  t.allow_failures = 3;
  EXPECT_EQ(Pair(3, 0.25f).run(t).verdict, Verdict::kWarning);  // still reported as warnings
  EXPECT_EQ(Pair(4, 0.25f).run(t).verdict, Verdict::kFailure);
  t.allow_failures = 2;
  EXPECT_EQ(Pair(3, 0.25f).run(t).verdict, Verdict::kFailure);
}

TEST(Verdict, UlpThresholdIsOneMoreTolerance) {
  // 1.0 versus 1.0 + k ulp (ulp 2⁻²³ above 1), only the ULP threshold active.
  model::Image a = flat_image(1, 1, 1.0f, 1.0f, 1.0f);
  Thresholds t;
  t.fail = t.warn = 0.0;
  t.fail_ulp = 4;
  t.warn_ulp = 2;
  auto with_ulps = [&](int k) {
    model::Image b = a;
    b.g[0] = 1.0f + static_cast<float>(k) * 0x1p-23f;
    return compare::compare_images(a, b, t);
  };
  EXPECT_EQ(with_ulps(2).verdict, Verdict::kPass);
  EXPECT_EQ(with_ulps(3).verdict, Verdict::kWarning);
  EXPECT_EQ(with_ulps(4).verdict, Verdict::kWarning);
  EXPECT_EQ(with_ulps(5).verdict, Verdict::kFailure);
  EXPECT_EQ(with_ulps(5).colour.max_ulp, 5u);
  // With the absolute threshold too, both must be exceeded: 5 ulps = 6e-7 < 1e-6.
  t.fail = 1e-6;
  EXPECT_NE(with_ulps(5).verdict, Verdict::kFailure);
}

TEST(Verdict, FailRelativeSparesLargeValuesWithSmallRelativeError) {
  // |a−b| = 1e-3 over a mean magnitude of ~100: relative 1e-5.
  model::Image a = flat_image(1, 1, 100.0f, 0.0f, 0.0f);
  model::Image b = flat_image(1, 1, 100.001f, 0.0f, 0.0f);
  Thresholds t;
  EXPECT_EQ(compare::compare_images(a, b, t).verdict, Verdict::kFailure);
  t.fail_relative = t.warn_relative = 1e-4;
  EXPECT_EQ(compare::compare_images(a, b, t).verdict, Verdict::kPass);
  t.fail_relative = 1e-6;
  EXPECT_EQ(compare::compare_images(a, b, t).verdict, Verdict::kFailure);
}

TEST(Verdict, NanFailsEvenWithGenerousThresholds) {
  model::Image a = flat_image(4, 4, 0.5f, 0.5f, 0.5f);
  model::Image b = a;
  b.b[5] = std::nanf("");
  Thresholds t;
  t.fail = t.warn = 1e30;
  t.fail_percent = 5.0;  // 1 of 16 pixels is 6.25%
  const auto c = compare::compare_images(a, b, t);
  EXPECT_EQ(c.colour.fail_pixels, 1u);
  EXPECT_EQ(c.verdict, Verdict::kFailure);
}

TEST(Verdict, CoverageOnlyDifferenceFailsWithNoColourError) {
  model::Image a = flat_image(4, 4, 0.5f, 0.5f, 0.5f, 1);
  model::Image b = a;
  b.coverage[7] = 0.0f;
  b.id[7] = 0;
  Thresholds t;
  t.allow_failures = 100;
  t.fail = t.warn = t.hard_fail = 1e30;
  const auto c = compare::compare_images(a, b, t);
  EXPECT_EQ(c.colour.fail_pixels, 0u);
  EXPECT_EQ(c.colour.warn_pixels, 0u);
  EXPECT_EQ(c.coverage.only_a, 1u);
  EXPECT_EQ(c.verdict, Verdict::kFailure);
  ASSERT_EQ(c.reasons.size(), 1u);
  EXPECT_NE(c.reasons[0].find("coverage differs"), std::string::npos);
}

}  // namespace
