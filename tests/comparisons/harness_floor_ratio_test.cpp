// Floor-ratio pairs: the gate keys, their validation, and the ratio on hand-built images
// whose expected values are worked out below in ulps of float32.
#if __has_include("shadeproof/harness/floor_ratio.hpp")
#include "harness/gate_test_util.hpp"
#include "shadeproof/harness/floor_ratio.hpp"
#include "shadeproof/harness/gate.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace shadeproof::harness {
namespace {

// 3×1 images, every pixel covered by primitive 1 unless changed.
model::Image image3() {
  model::Image im(3, 1);
  for (std::size_t i = 0; i < 3; ++i) {
    im.coverage[i] = 1.0f;
    im.id[i] = 1;
  }
  return im;
}

constexpr double kUlp1 = 0x1p-23;    // float32 spacing on [1, 2)
constexpr double kUlpHalf = 0x1p-24; // on [0.5, 1)

// Pixel 0: R truth 1, floor 1 + 8 ulp, a 1 + 30 ulp:   r = 30 / (2·8 + 4) = 1.5.
//          G truth 0.5, floor 0.5, a 0.5 + 2 ulp:       r = 2 / (2·0 + 4) = 0.5.
//          B all 0:                                     r = 0.
// Pixel 1: R truth 1, floor 1 − 1 ulp (2^-24 below 1, the spacing below 1), a 1 + 6 ulp:
//          f = 2^-24 = ½ ulp(1), r = 6 / (2·½ + 4) = 1.2. G, B equal: r = 0.
// Pixel 2: background in both, with another value in a: not compared.
struct Fixture {
  model::Image truth = image3(), floor = image3(), a = image3();
  Fixture() {
    truth.r[0] = 1.0f; floor.r[0] = static_cast<float>(1 + 8 * kUlp1); a.r[0] = static_cast<float>(1 + 30 * kUlp1);
    truth.g[0] = 0.5f; floor.g[0] = 0.5f; a.g[0] = static_cast<float>(0.5 + 2 * kUlpHalf);
    truth.r[1] = 1.0f; floor.r[1] = static_cast<float>(1 - kUlpHalf); a.r[1] = static_cast<float>(1 + 6 * kUlp1);
    truth.coverage[2] = 0.0f; truth.id[2] = 0; a.coverage[2] = 0.0f; a.id[2] = 0; a.r[2] = 100.0f;
  }
};

TEST(HarnessFloorRatio, HandComputedRatios) {
  const Fixture f;
  const FloorRatio r = floor_ratio(f.truth, f.a, f.floor, 2, 4, 1.25);
  EXPECT_EQ(r.compared_pixels, 2u);
  EXPECT_DOUBLE_EQ(r.max, 1.5);
  EXPECT_EQ(r.x, 0);
  EXPECT_EQ(r.y, 0);
  EXPECT_EQ(r.channel, 0);
  EXPECT_EQ(r.truth, 1.0f);
  EXPECT_EQ(r.over_pixels, 1u);  // 1.5 > 1.25, 1.2 is not
  EXPECT_EQ(floor_ratio(f.truth, f.a, f.floor, 2, 4, 1.1).over_pixels, 2u);
  EXPECT_EQ(floor_ratio(f.truth, f.a, f.floor, 2, 4, 1.5).over_pixels, 0u);  // r ≤ R passes
  // k = 0: the ulps alone, 30 / 4 = 7.5.
  EXPECT_DOUBLE_EQ(floor_ratio(f.truth, f.a, f.floor, 0, 4, 10).max, 7.5);
}

TEST(HarnessFloorRatio, NotANumberIsInfinitelyFar) {
  Fixture f;
  f.a.b[1] = std::numeric_limits<float>::quiet_NaN();
  const FloorRatio r = floor_ratio(f.truth, f.a, f.floor, 2, 4, 1e30);
  EXPECT_TRUE(std::isinf(r.max));
  EXPECT_EQ(r.x, 1);
  EXPECT_EQ(r.channel, 2);
  EXPECT_EQ(r.over_pixels, 1u);
}

TEST(HarnessFloorRatio, PairPassesWithinAndFailsBeyondMaxRatio) {
  if (!comparison_available()) GTEST_SKIP() << "no comparison library in this build";
  const Fixture f;
  Thresholds t;
  t.floor = "reference-f32in";
  t.max_ratio = 2.0;
  const PairOutcome pass = compare_floor_ratio_pair(f.truth, f.a, f.floor, t);
  EXPECT_EQ(pass.verdict, Verdict::pass);
  EXPECT_DOUBLE_EQ(pass.metrics.at("ratio_max"), 1.5);
  EXPECT_EQ(pass.metrics.at("ratio_over_pixels"), 0.0);
  t.max_ratio = 1.25;
  const PairOutcome fail = compare_floor_ratio_pair(f.truth, f.a, f.floor, t);
  EXPECT_EQ(fail.verdict, Verdict::fail);
  ASSERT_EQ(fail.failures.size(), 1u);
  EXPECT_NE(fail.failures[0].find("1 pixels"), std::string::npos) << fail.failures[0];
  EXPECT_NE(fail.failures[0].find("worst 1.5 at (0, 0) R"), std::string::npos) << fail.failures[0];
  t.allow_failures = 1;
  EXPECT_EQ(compare_floor_ratio_pair(f.truth, f.a, f.floor, t).verdict, Verdict::pass);
  // Coverage is still gated: the background pixel covered in a only.
  Fixture g;
  g.a.coverage[2] = 1.0f;
  g.truth.coverage[2] = 0.0f;
  g.a.id[2] = 1;
  t.max_ratio = 2.0;
  t.allow_failures = 0;
  EXPECT_EQ(compare_floor_ratio_pair(g.truth, g.a, g.floor, t).verdict, Verdict::fail);
}

using testing::gate_with_pair;
using testing::GateRefusal;

TEST(HarnessFloorRatio, GateKeysAndDefaults) {
  const Gate gate = parse_gate(
      gate_with_pair(R"({"a": "fast-accurate", "floor": "reference-f32in", "max-ratio": 8,
                    "allow-coverage": 0, "why": "x"})"),
      "gate.json", {});
  const Thresholds& t = gate.defaults.pairs.at(0).thresholds;
  EXPECT_EQ(gate.defaults.pairs[0].b, "truth");
  EXPECT_EQ(t.floor, "reference-f32in");
  EXPECT_EQ(t.floor_factor, 2.0);
  EXPECT_EQ(t.floor_ulp, 4.0);
  EXPECT_EQ(t.max_ratio.value_or(-1), 8.0);
}

class HarnessFloorRatioRefuses : public ::testing::TestWithParam<GateRefusal> {};

TEST_P(HarnessFloorRatioRefuses, NamingFileFieldAndProblem) {
  testing::expect_gate_refused(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HarnessFloorRatioRefuses,
    ::testing::Values(
        GateRefusal{"no_max_ratio", R"({"a": "fast-fast", "floor": "reference-f32in", "why": "x"})",
            "/default/pairs/0", "'max-ratio'"},
        GateRefusal{"negative_ulp",
            R"({"a": "fast-fast", "floor": "reference-f32in", "max-ratio": 4, "floor-ulp": -1, "why": "x"})",
            "/default/pairs/0/floor-ulp", "expected a number in"},
        GateRefusal{"zero_ratio", R"({"a": "fast-fast", "floor": "reference-f32in", "max-ratio": 0, "why": "x"})",
            "/default/pairs/0/max-ratio", "positive"},
        GateRefusal{"string_factor",
            R"({"a": "fast-fast", "floor": "reference-f32in", "max-ratio": 4, "floor-factor": "2", "why": "x"})",
            "/default/pairs/0/floor-factor", "expected a number"},
        GateRefusal{"both_zero",
            R"({"a": "fast-fast", "floor": "reference-f32in", "max-ratio": 4, "floor-factor": 0, "floor-ulp": 0, "why": "x"})",
            "/default/pairs/0/floor-ulp", "both 0"},
        GateRefusal{"colour_threshold",
            R"({"a": "fast-fast", "floor": "reference-f32in", "max-ratio": 4, "fail": 1e-5, "why": "x"})",
            "/default/pairs/0/fail", "max-ratio alone"},
        GateRefusal{"ratio_without_floor", R"({"a": "fast-fast", "max-ratio": 4, "why": "x"})",
            "/default/pairs/0/max-ratio", "needs 'floor'"},
        GateRefusal{"unknown_floor", R"({"a": "fast-fast", "floor": "reference-f32", "max-ratio": 4, "why": "x"})",
            "/default/pairs/0/floor", "unknown configuration 'reference-f32'"},
        GateRefusal{"floor_is_a", R"({"a": "fast-fast", "floor": "fast-fast", "max-ratio": 4, "why": "x"})",
            "/default/pairs/0/floor", "third configuration"}),
    testing::refusal_name);

}  // namespace
}  // namespace shadeproof::harness
#endif
