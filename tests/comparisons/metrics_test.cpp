// Colour metrics and coverage differences on hand-made images with hand-computed values.
#include "compare_test_support.hpp"
#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace shadeproof;
using compare::PixelClass;
using compare::Thresholds;
using compare::Verdict;
using test::flat_image;

// 2×2, colour (0.5, 0.25, 0.25) everywhere; B differs by 0.25 in R at (1, 0) and by 0.125
// in G at (0, 1). Twelve values, two errors.
struct TwoErrors : ::testing::Test {
  model::Image a = flat_image(2, 2, 0.5f, 0.25f, 0.25f);
  model::Image b = flat_image(2, 2, 0.5f, 0.25f, 0.25f);
  void SetUp() override {
    b.r[b.index(1, 0)] = 0.75f;
    b.g[b.index(0, 1)] = 0.375f;
  }
};

TEST_F(TwoErrors, MeanRmsPsnrAndMaxOverAllChannels) {
  const compare::Comparison c = compare::compare_images(a, b, Thresholds{});
  const compare::ColourErrors& e = c.colour;
  EXPECT_EQ(e.compared_pixels, 4u);
  EXPECT_DOUBLE_EQ(e.mean_abs, (0.25 + 0.125) / 12.0);
  const double rmse = std::sqrt((0.0625 + 0.015625) / 12.0);
  EXPECT_DOUBLE_EQ(e.rmse, rmse);
  EXPECT_DOUBLE_EQ(e.peak, 1.0);  // no value above 1
  EXPECT_DOUBLE_EQ(e.psnr, 20.0 * std::log10(1.0 / rmse));
  EXPECT_EQ(e.max_abs, 0.25);
  EXPECT_EQ(e.max_abs_at.x, 1);
  EXPECT_EQ(e.max_abs_at.y, 0);
  EXPECT_EQ(e.max_abs_at.channel, 0);
  EXPECT_EQ(e.max_abs_at.a, 0.5f);
  EXPECT_EQ(e.max_abs_at.b, 0.75f);
  EXPECT_EQ(e.max_abs_rgb_a, (std::array<float, 3>{0.5f, 0.25f, 0.25f}));
  EXPECT_EQ(e.max_abs_rgb_b, (std::array<float, 3>{0.75f, 0.25f, 0.25f}));
}

TEST_F(TwoErrors, PerChannelFigures) {
  const compare::ColourErrors e = compare::compare_images(a, b, Thresholds{}).colour;
  EXPECT_EQ(e.channels[0].max_abs, 0.25);
  EXPECT_DOUBLE_EQ(e.channels[0].mean_abs, 0.25 / 4.0);
  EXPECT_DOUBLE_EQ(e.channels[0].rmse, 0.125);  // sqrt(0.0625 / 4)
  EXPECT_EQ(e.channels[1].max_abs, 0.125);
  EXPECT_EQ(e.channels[1].max_abs_at.x, 0);
  EXPECT_EQ(e.channels[1].max_abs_at.y, 1);
  EXPECT_DOUBLE_EQ(e.channels[1].rmse, 0.0625);  // sqrt(0.015625 / 4)
  EXPECT_EQ(e.channels[2].max_abs, 0.0);
  EXPECT_EQ(e.channels[2].max_ulp, 0u);
}

TEST_F(TwoErrors, UlpsBitsAndRelativeError) {
  const compare::ColourErrors e = compare::compare_images(a, b, Thresholds{}).colour;
  // 0.5 → 0.75: 0.25 in a binade of ulp 2⁻²⁴ is 2²² ulps; 0.25 → 0.375: 0.125 / 2⁻²⁵ = 2²².
  EXPECT_EQ(e.channels[0].max_ulp, 1u << 22);
  EXPECT_EQ(e.channels[1].max_ulp, 1u << 22);
  EXPECT_EQ(e.max_ulp, 1u << 22);
  EXPECT_EQ(e.max_ulp_at.x, 1);  // the first of the tie in scan order
  EXPECT_DOUBLE_EQ(e.mean_ulp, 2.0 * (1 << 22) / 12.0);
  EXPECT_DOUBLE_EQ(e.channels[0].mean_ulp, (1 << 22) / 4.0);
  EXPECT_EQ(e.bits_histogram[0], 10u);   // ten exact values
  EXPECT_EQ(e.bits_histogram[22], 2u);   // log2(1 + 2²²) just above 22
  EXPECT_DOUBLE_EQ(e.max_bits, std::log2(1.0 + (1 << 22)));
  // |a−b|/max(|a|, 2⁻¹⁰): 0.25/0.5 = 0.125/0.25 = 0.5.
  EXPECT_EQ(e.max_relative, 0.5);
  EXPECT_EQ(e.max_relative_at.x, 1);
  EXPECT_EQ(e.warn_pixels, 2u);
  EXPECT_EQ(e.fail_pixels, 2u);
  EXPECT_DOUBLE_EQ(e.fail_percent, 50.0);
}

TEST(Metrics, RelativeErrorUsesTheFloorNearZero) {
  model::Image a = flat_image(1, 1, 0.0f, 1.0f, 1.0f);
  model::Image b = flat_image(1, 1, 1.0f / 8192.0f, 1.0f, 1.0f);
  const compare::ColourErrors e = compare::compare_images(a, b, Thresholds{}).colour;
  EXPECT_EQ(e.max_relative, (1.0 / 8192.0) * 1024.0);  // 2⁻¹³ / 2⁻¹⁰ = 0.125
}

TEST(Metrics, PeakOfPsnrIsTheLargestMagnitude) {
  // idiff: peak = max(1, largest |value|), here |−3|; RMSE over three values, one error 3.
  model::Image a = flat_image(1, 1, -3.0f, 0.0f, 0.0f);
  model::Image b = flat_image(1, 1, 0.0f, 0.0f, 0.0f);
  const compare::ColourErrors e = compare::compare_images(a, b, Thresholds{}).colour;
  EXPECT_EQ(e.peak, 3.0);
  EXPECT_DOUBLE_EQ(e.rmse, std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(e.psnr, 20.0 * std::log10(3.0 / std::sqrt(3.0)));
}

TEST(Metrics, IdenticalImagesHaveInfinitePsnr) {
  const model::Image a = flat_image(3, 2, 0.1f, 0.2f, 0.3f);
  const compare::Comparison c = compare::compare_images(a, a, Thresholds{});
  EXPECT_EQ(c.colour.mean_abs, 0.0);
  EXPECT_EQ(c.colour.max_abs, 0.0);
  EXPECT_TRUE(std::isinf(c.colour.psnr));
  EXPECT_EQ(c.verdict, Verdict::kPass);
}

TEST(Metrics, NanAndInfinityAreCountedApart) {
  model::Image a = flat_image(2, 1, 0.5f, 0.5f, 0.5f);
  model::Image b = flat_image(2, 1, 0.5f, 0.5f, 0.5f);
  b.g[0] = std::numeric_limits<float>::quiet_NaN();
  b.b[1] = std::numeric_limits<float>::infinity();
  const compare::ColourErrors e = compare::compare_images(a, b, Thresholds{}).colour;
  EXPECT_EQ(e.nan_values, 1u);
  EXPECT_EQ(e.channels[1].nan_values, 1u);
  EXPECT_EQ(e.nonfinite_mismatches, 1u);
  EXPECT_TRUE(std::isinf(e.max_abs));
  EXPECT_EQ(e.max_abs_at.x, 1);
  EXPECT_EQ(e.max_abs_at.channel, 2);
  EXPECT_EQ(e.mean_abs, 0.0);  // neither enters the sums
  EXPECT_EQ(e.fail_pixels, 2u);
  // The same infinity in both is equal.
  model::Image c = flat_image(1, 1, std::numeric_limits<float>::infinity(), 0.0f, 0.0f);
  EXPECT_EQ(compare::compare_images(c, c, Thresholds{}).verdict, Verdict::kPass);
}

TEST(Coverage, UncoveredPixelsAreNeverColourError) {
  // 4×1: A covers x = 0..2, B covers x = 0..1; B's colour at x = 2 (and 3) is far off.
  model::Image a = flat_image(4, 1, 0.5f, 0.5f, 0.5f);
  model::Image b = flat_image(4, 1, 0.5f, 0.5f, 0.5f);
  a.coverage[3] = 0.0f;
  b.coverage[2] = b.coverage[3] = 0.0f;
  b.r[2] = b.r[3] = 100.0f;
  const compare::Comparison c = compare::compare_images(a, b, Thresholds{});
  EXPECT_EQ(c.colour.compared_pixels, 2u);
  EXPECT_EQ(c.colour.max_abs, 0.0);
  EXPECT_EQ(c.colour.fail_pixels, 0u);
  EXPECT_EQ(c.coverage.only_a, 1u);
  EXPECT_EQ(c.coverage.only_b, 0u);
  EXPECT_EQ(c.coverage.neither, 1u);
  EXPECT_EQ(c.coverage.edge, 1u);  // x = 2 borders uncovered x = 3 in A
  EXPECT_EQ(c.coverage.mask[2], PixelClass::kOnlyA);
  EXPECT_EQ(c.verdict, Verdict::kFailure);  // a coverage difference always fails
  Thresholds generous;
  generous.fail = generous.warn = generous.hard_fail = 1e9;
  generous.allow_failures = 1000;
  EXPECT_EQ(compare::compare_images(a, b, generous).verdict, Verdict::kFailure);
  Thresholds ignoring;
  ignoring.ignore_coverage = true;
  EXPECT_EQ(compare::compare_images(a, b, ignoring).verdict, Verdict::kPass);
}

TEST(Coverage, DifferentIdsInsideAndAtTheEdgeOfAPatch) {
  // 7×7 of id 1; in B a 3×3 patch of id 2 centred at (3, 3): 9 differ, 8 at its edge.
  model::Image a = flat_image(7, 7, 0.5f, 0.5f, 0.5f, 1);
  model::Image b = flat_image(7, 7, 0.5f, 0.5f, 0.5f, 1);
  for (int y = 2; y <= 4; ++y) {
    for (int x = 2; x <= 4; ++x) {
      b.id[b.index(x, y)] = 2;
      b.r[b.index(x, y)] = 0.9f;  // a different surface: not a colour error
    }
  }
  const compare::Comparison c = compare::compare_images(a, b, Thresholds{});
  EXPECT_TRUE(c.coverage.ids_compared);
  EXPECT_EQ(c.coverage.id_differs, 9u);
  EXPECT_EQ(c.coverage.edge, 8u);
  EXPECT_EQ(c.coverage.is_edge[b.index(3, 3)], 0);
  EXPECT_EQ(c.colour.compared_pixels, 40u);
  EXPECT_EQ(c.colour.max_abs, 0.0);
  EXPECT_EQ(c.verdict, Verdict::kFailure);
}

TEST(Coverage, IdsAreComparedOnlyWhenBothImagesHaveThem) {
  const model::Image a = flat_image(3, 3, 0.5f, 0.5f, 0.5f, 5);
  const model::Image b = flat_image(3, 3, 0.5f, 0.5f, 0.5f, 0);  // e.g. from a PNG
  const compare::Comparison c = compare::compare_images(a, b, Thresholds{});
  EXPECT_FALSE(c.coverage.ids_compared);
  EXPECT_EQ(c.coverage.ids_not_compared_because,
            "B has no primitive ids (no covered pixel with a non-zero id)");
  EXPECT_EQ(c.coverage.id_differs, 0u);
  EXPECT_EQ(c.verdict, Verdict::kPass);
  EXPECT_EQ(compare::compare_images(b, a, Thresholds{}).coverage.ids_not_compared_because.rfind(
                "A has no", 0),
            0u);
  EXPECT_EQ(compare::compare_images(b, b, Thresholds{}).coverage.ids_not_compared_because.rfind(
                "neither image has", 0),
            0u);
  EXPECT_TRUE(compare::compare_images(a, a, Thresholds{}).coverage.ids_not_compared_because.empty());
}

TEST(Coverage, SizeMismatchNamesBothFiles) {
  const model::Image a = flat_image(3, 3, 0, 0, 0);
  const model::Image b = flat_image(3, 4, 0, 0, 0);
  try {
    compare::require_same_size(a, "ref.exr", b, "test.exr");
    FAIL() << "expected InputError";
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "test.exr");
    EXPECT_NE(std::string(e.what()).find("3x4 differs from 3x3 of ref.exr"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(compare::require_same_size(a, "ref.exr", a, "ref.exr"));
}

}  // namespace
