// Thresholds in an image's own output steps (model::Image::step; POV-Ray's exposures,
// docs/povray.md): the per-value verdict, the EXR channels that carry the steps, and the gate
// keys fail-steps / warn-steps.
#include "compare_test_support.hpp"
#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/image.hpp"

#if __has_include("shadeproof/harness/gate.hpp")
#include "harness/gate_test_util.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#define SHADEPROOF_STEPS_TEST_HARNESS 1
#endif

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace shadeproof;
namespace fs = std::filesystem;

constexpr float kStep = 1.0f / 65535.0f;

// 1×2 images: pixel 0 read at exposure 2^0 (step 1/65535), pixel 1 at 2^-3 (step 8/65535).
model::Image with_steps() {
  model::Image a = test::flat_image(2, 1, 0.5f, 0.5f, 0.5f);
  a.r[1] = a.g[1] = a.b[1] = 6.0f;
  for (auto& step : a.step) step = {kStep, 8 * kStep};
  return a;
}

// One threshold per value (the steps of B, the image under test): 0.6 of pixel 0's step fails at 0.566 steps, where 0.6 of pixel 0's
// step on pixel 1 (whose step is 8 times larger) is 0.075 of its own and passes; 4.8 steps of
// pixel 0 on pixel 1 are 0.6 of its own and fail.
TEST(Steps, EachValueIsJudgedInItsOwnStep) {
  const model::Image b = with_steps();
  compare::Thresholds t;
  t.fail = t.warn = 0.0;
  t.fail_steps = 0.566;
  t.warn_steps = 0.5;
  auto run = [&](float error0, float error1) {
    model::Image a = test::flat_image(2, 1, 0.5f, 0.5f, 0.5f);  // the truth: no steps
    a.r[1] = a.g[1] = a.b[1] = 6.0f;
    a.g[0] += error0;
    a.g[1] += error1;
    return compare::compare_images(a, b, t);
  };
  EXPECT_EQ(run(0.4f * kStep, 0.0f).verdict, compare::Verdict::kPass);
  EXPECT_EQ(run(0.53f * kStep, 0.0f).verdict, compare::Verdict::kWarning);
  const auto fails = run(0.6f * kStep, 0.0f);
  EXPECT_EQ(fails.verdict, compare::Verdict::kFailure);
  EXPECT_EQ(fails.colour.fail_pixels, 1u);
  // 0.5 + 0.6 steps rounded to float: within half an ulp of 0.5 (2^-25 = 0.002 steps).
  EXPECT_NEAR(fails.colour.max_steps, 0.6, 0.002);
  EXPECT_EQ(fails.colour.max_steps_at.x, 0);
  EXPECT_EQ(run(0.0f, 0.6f * kStep).verdict, compare::Verdict::kPass);
  const auto big = run(0.0f, 4.8f * kStep);
  EXPECT_EQ(big.verdict, compare::Verdict::kFailure);
  EXPECT_EQ(big.colour.max_steps_at.x, 1);
  EXPECT_NEAR(big.colour.max_steps, 0.6, 0.002);  // 6 + 4.8 small steps, half an ulp of 6: 0.004 small steps
}

// A step of 0 means an exact value: any difference is infinitely many steps and fails.
TEST(Steps, AZeroStepFailsAnyDifference) {
  model::Image b = with_steps();
  b.step[1][0] = 0.0f;
  model::Image a = b;
  a.g[0] = std::nextafter(a.g[0], 1.0f);
  compare::Thresholds t;
  t.fail = t.warn = 0.0;
  t.fail_steps = 1e6;
  const auto c = compare::compare_images(a, b, t);
  EXPECT_EQ(c.verdict, compare::Verdict::kFailure);
  EXPECT_EQ(c.colour.max_steps, std::numeric_limits<double>::infinity());
}

TEST(Steps, AThresholdInStepsNeedsAnImageWithSteps) {
  const model::Image plain = test::flat_image(2, 1, 0.5f, 0.5f, 0.5f);
  compare::Thresholds t;
  t.fail_steps = 1;
  EXPECT_THROW(compare::compare_images(with_steps(), plain, t), std::invalid_argument);
  // Without a steps threshold, an image with steps compares as any other.
  EXPECT_EQ(compare::compare_images(with_steps(), with_steps(), compare::Thresholds{}).verdict,
            compare::Verdict::kPass);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("shadeproof_steps_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Steps, ExrCarriesTheStepsBitForBitAndOnlyWhenThereAreSome) {
  const fs::path dir = fresh_dir("exr");
  const model::Image a = with_steps();
  model::write_exr((dir / "steps.exr").string(), a);
  const model::Image back = model::read_exr((dir / "steps.exr").string());
  ASSERT_TRUE(back.has_step());
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(back.step[c], a.step[c]) << c;
  model::write_exr((dir / "plain.exr").string(), test::flat_image(2, 1, 0.5f, 0.5f, 0.5f));
  EXPECT_FALSE(model::read_exr((dir / "plain.exr").string()).has_step());
  // Steps of the wrong size are refused on writing, naming the file.
  model::Image bad = a;
  bad.step[2].pop_back();
  EXPECT_THROW(model::write_exr((dir / "bad.exr").string(), bad), model::IoError);
}

// A file whose step channel holds a value that is no step (negative, NaN, infinite) is refused,
// naming the file, the channel and the pixel.
TEST(Steps, ExrStepsThatAreNoStepAreRefused) {
  const fs::path dir = fresh_dir("bad");
  for (const float wrong : {-1.0f, std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity()}) {
    model::Image a = with_steps();
    a.step[1][1] = wrong;
    const std::string path = (dir / "wrong.exr").string();
    model::write_exr(path, a);
    try {
      model::read_exr(path);
      ADD_FAILURE() << "accepted a step of " << wrong;
    } catch (const model::IoError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("step.G at x 1, y 0"), std::string::npos) << what;
    }
  }
}

#if SHADEPROOF_STEPS_TEST_HARNESS

using harness::testing::GateRefusal;

TEST(Steps, GateKeysAreReadAndAPairWithoutStepsFails) {
  const harness::Gate gate = harness::parse_gate(
      harness::testing::gate_with_pair(R"({"a": "povray", "b": "reference-raycast", "fail-steps": 0.566,
                    "warn-steps": 0.5, "allow-coverage": 0, "why": "x"})"),
      "gate.json", {});
  const harness::Thresholds& t = gate.defaults.pairs.at(0).thresholds;
  EXPECT_EQ(t.fail_steps.value_or(-1), 0.566);
  EXPECT_EQ(t.warn_steps.value_or(-1), 0.5);
  // Judged in steps alone: an error of 0.4 steps passes whatever fail would have said. As the
  // runner calls it: compare_pair(the gate's b, the gate's a), a (povray) carrying the steps.
  const model::Image a = with_steps();
  model::Image truth = a;
  truth.step = {};
  truth.r[0] += 0.4f * kStep;
  EXPECT_EQ(harness::compare_pair(truth, a, t).verdict, harness::Verdict::pass);
  truth.r[0] += 0.3f * kStep;
  EXPECT_EQ(harness::compare_pair(truth, a, t).verdict, harness::Verdict::fail);
  // a without steps: the pair fails and says why.
  const model::Image plain = test::flat_image(2, 1, 0.5f, 0.5f, 0.5f);
  const harness::PairOutcome out = harness::compare_pair(with_steps(), plain, t);
  EXPECT_EQ(out.verdict, harness::Verdict::fail);
  ASSERT_FALSE(out.failures.empty());
  EXPECT_NE(out.failures[0].find("no output steps"), std::string::npos) << out.failures[0];
}

class StepsGateRefuses : public ::testing::TestWithParam<GateRefusal> {};

TEST_P(StepsGateRefuses, NamingFileFieldAndProblem) {
  harness::testing::expect_gate_refused(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StepsGateRefuses,
    ::testing::Values(
        GateRefusal{"absolute_too", R"({"a": "povray", "fail-steps": 0.5, "fail": 1e-5, "why": "x"})",
            "/default/pairs/0/fail", "own output steps alone"},
        GateRefusal{"relative_too", R"({"a": "povray", "fail-steps": 0.5, "failrelative": 1e-3, "why": "x"})",
            "/default/pairs/0/failrelative", "own output steps alone"},
        GateRefusal{"with_floor",
            R"({"a": "povray", "fail-steps": 0.5, "floor": "reference-f32in", "max-ratio": 4, "why": "x"})",
            "/default/pairs/0/floor", "own output steps alone"},
        GateRefusal{"warn_alone", R"({"a": "povray", "warn-steps": 0.5, "why": "x"})",
            "/default/pairs/0/warn-steps", "needs 'fail-steps'"},
        GateRefusal{"warn_above", R"({"a": "povray", "fail-steps": 0.5, "warn-steps": 0.6, "why": "x"})",
            "/default/pairs/0/warn-steps", "above fail-steps"},
        GateRefusal{"negative", R"({"a": "povray", "fail-steps": -1, "why": "x"})",
            "/default/pairs/0/fail-steps", "expected a number in"},
        GateRefusal{"string", R"({"a": "povray", "fail-steps": "0.5", "why": "x"})",
            "/default/pairs/0/fail-steps", "expected a number"}),
    harness::testing::refusal_name);

#endif

}  // namespace
