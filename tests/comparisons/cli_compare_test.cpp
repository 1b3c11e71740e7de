// `shadeproof compare` end to end: exit codes, messages and the files it writes.
#include "compare_test_support.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"

#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof;

using shadeproof::test::CliRun;

CliRun shadeproof_compare(const std::string& arguments) { return shadeproof::test::run_shadeproof("compare", arguments); }

struct CliCompare : ::testing::Test {
  fs::path dir;
  std::string a, b, same, small, missing_coverage;
  void SetUp() override {
    dir = fs::path(testing::TempDir()) /
          ("shadeproof_cli_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    model::Image ia = test::flat_image(8, 6, 0.5f, 0.25f, 0.125f, 1);
    model::Image ib = ia;
    ib.r[ib.index(3, 2)] = 0.5f + 1e-5f;  // one pixel over 1e-6
    a = (dir / "a.exr").string();
    b = (dir / "b.exr").string();
    same = (dir / "same.exr").string();
    small = (dir / "small.exr").string();
    missing_coverage = (dir / "hole.exr").string();
    model::write_exr(a, ia);
    model::write_exr(b, ib);
    model::write_exr(same, ia);
    model::write_exr(small, test::flat_image(4, 4, 0.5f, 0.25f, 0.125f, 1));
    model::Image hole = ia;
    hole.coverage[5] = 0.0f;
    hole.id[5] = 0;
    model::write_exr(missing_coverage, hole);
  }
};

TEST_F(CliCompare, IdenticalImagesPass) {
  const CliRun run = shadeproof_compare(a + " " + same);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("Mean error = 0"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.substr(run.output.size() - 5), "PASS\n") << run.output;
}

TEST_F(CliCompare, FailureExitsOneAndWarningZero) {
  const CliRun fail = shadeproof_compare(a + " " + b);
  EXPECT_EQ(fail.exit_code, 1) << fail.output;
  EXPECT_NE(fail.output.find("@ (3, 2, R)"), std::string::npos) << fail.output;
  EXPECT_NE(fail.output.find("FAILURE"), std::string::npos) << fail.output;
  const CliRun warn = shadeproof_compare(a + " " + b + " --fail 1e-3 --warn 1e-6");
  EXPECT_EQ(warn.exit_code, 0) << warn.output;
  EXPECT_NE(warn.output.find("WARNING"), std::string::npos) << warn.output;
  const CliRun allowed = shadeproof_compare(a + " " + b + " --allow-failures 1 --warn 1");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  const CliRun ulp = shadeproof_compare(a + " " + b + " --fail 0 --fail-ulp 200 --warn 1");
  EXPECT_EQ(ulp.exit_code, 0) << ulp.output;  // 1e-5 at 0.5 is 167 ulps
  const CliRun ulp_fail = shadeproof_compare(a + " " + b + " --fail 0 --fail-ulp 100");
  EXPECT_EQ(ulp_fail.exit_code, 1) << ulp_fail.output;
}

// --fail-steps: measured in B's own steps (its step channels): b's one error, 0.5f + 1e-5f − 0.5
// = 1.00136e-5 as floats, is 0.656
// of a step of 1/65535 (fails at 0.5 steps, passes at 1); an image under test without steps
// is refused, exit 2 naming it.
TEST_F(CliCompare, FailStepsJudgesInTheImageUnderTestsOwnSteps) {
  model::Image stepped = test::flat_image(8, 6, 0.5f, 0.25f, 0.125f, 1);
  stepped.r[stepped.index(3, 2)] = 0.5f + 1e-5f;
  for (auto& step : stepped.step) step.assign(stepped.pixel_count(), 1.0f / 65535.0f);
  const std::string with_steps = (dir / "stepped.exr").string();
  model::write_exr(with_steps, stepped);
  const CliRun fails = shadeproof_compare(a + " " + with_steps + " --fail 0 --fail-steps 0.5");
  EXPECT_EQ(fails.exit_code, 1) << fails.output;
  EXPECT_NE(fails.output.find("Max error in B's steps = 0.656"), std::string::npos) << fails.output;
  const CliRun passes = shadeproof_compare(a + " " + with_steps + " --fail 0 --warn 0 --fail-steps 1");
  EXPECT_EQ(passes.exit_code, 0) << passes.output;
  const CliRun refused = shadeproof_compare(a + " " + b + " --fail-steps 1");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(b), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("has no step channels"), std::string::npos) << refused.output;
}

TEST_F(CliCompare, CoverageDifferenceFailsUnlessIgnored) {
  const CliRun run = shadeproof_compare(a + " " + missing_coverage + " --fail 1 --warn 1");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("1 pixels in A only"), std::string::npos) << run.output;
  EXPECT_EQ(shadeproof_compare(a + " " + missing_coverage + " --ignore-coverage").exit_code, 0);
}

TEST_F(CliCompare, BadInputExitsTwoNamingTheFile) {
  const CliRun size = shadeproof_compare(a + " " + small);
  EXPECT_EQ(size.exit_code, 2) << size.output;
  EXPECT_NE(size.output.find(small), std::string::npos) << size.output;
  EXPECT_NE(size.output.find("4x4 differs from 8x6"), std::string::npos) << size.output;
  const std::string nowhere = (dir / "nowhere.exr").string();
  const CliRun missing = shadeproof_compare(a + " " + nowhere);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find(nowhere), std::string::npos) << missing.output;
  const std::string text = (dir / "text.exr").string();
  std::ofstream(text) << "hello";
  const CliRun garbage = shadeproof_compare(text + " " + a);
  EXPECT_EQ(garbage.exit_code, 2) << garbage.output;
  EXPECT_NE(garbage.output.find("neither an OpenEXR nor a PNG"), std::string::npos);
  EXPECT_EQ(shadeproof_compare(a + " " + b + " --failpercent 200").exit_code, 2);
  EXPECT_EQ(shadeproof_compare(a).exit_code, 2);
}

// Every output option refuses to overwrite an input or to write into a missing directory,
// before reading the images; the inputs stay as they were.
TEST_F(CliCompare, OutputsThatWouldOverwriteAnInputOrHaveNoDirectoryAreRefused) {
  const auto size_before = fs::file_size(b);
  for (const char* option : {"-o", "--json", "--heatmap", "--mask"}) {
    for (const std::string& target : {b, (dir / "none" / "out").string()}) {
      const CliRun run = shadeproof_compare(a + " " + b + " " + option + " " + target);
      EXPECT_EQ(run.exit_code, 2) << option << " " << target << ": " << run.output;
      EXPECT_NE(run.output.find(std::string("error: ") + option + ": " + target), std::string::npos)
          << run.output;
      EXPECT_EQ(run.output.find("Comparing"), std::string::npos) << run.output;
    }
  }
  EXPECT_EQ(fs::file_size(b), size_before);
  EXPECT_NO_THROW(model::read_exr(b));
  EXPECT_FALSE(fs::exists(dir / "none"));
  // Each image output needs its format's name.
  for (const auto& [option, name, expected] :
       {std::tuple{"-o", "d.png", ".exr"}, std::tuple{"--heatmap", "h.exr", ".png"},
        std::tuple{"--mask", "m.jpg", ".png"}}) {
    const std::string target = (dir / name).string();
    const CliRun run = shadeproof_compare(a + " " + b + " " + option + " " + target);
    EXPECT_EQ(run.exit_code, 2) << option << " " << target << ": " << run.output;
    EXPECT_NE(run.output.find(std::string("expected a ") + expected + " file name"),
              std::string::npos)
        << run.output;
    EXPECT_FALSE(fs::exists(target));
  }
}

TEST_F(CliCompare, WritesJsonDiffHeatmapAndMask) {
  const std::string json = (dir / "r.json").string(), diff = (dir / "d.exr").string();
  const std::string heat = (dir / "h.png").string(), mask = (dir / "m.png").string();
  const CliRun run = shadeproof_compare(a + " " + missing_coverage + " --json " + json + " --diff " +
                                     diff + " --heatmap " + heat + " --mask " + mask);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(report["verdict"], "FAILURE");
  EXPECT_EQ(report["coverage"]["only_a"], 1);
  EXPECT_EQ(report["colour"]["compared_pixels"], 47);
  EXPECT_EQ(report["thresholds"]["fail"], 1e-6);
  const model::Image d = model::read_exr(diff);
  EXPECT_EQ(d.width, 8);
  EXPECT_EQ(d.coverage[5], 0.0f);  // not compared
  EXPECT_EQ(d.id[5], 2u);          // PixelClass::kOnlyA
  const model::Image m = model::read_png(mask, model::PngEncoding::kLinear);
  EXPECT_EQ(m.r[5], 128.0f / 255.0f);  // red, half intensity: an edge pixel
  EXPECT_EQ(m.b[5], 0.0f);
  EXPECT_EQ(model::read_png(heat, model::PngEncoding::kLinear).height, 6);
}

}  // namespace

namespace {

// A NaN threshold would make every comparison pass and a negative count would wrap around
// to "allow everything": both are usage errors. inf (the default of --hardfail) is accepted.
TEST_F(CliCompare, ThresholdsRefuseNanAndNegativeValuesAndAcceptInf) {
  for (const char* option : {"--fail nan", "--warn nan", "--hardfail nan", "--fail -1",
                             "--failrelative -0.5", "--allow-failures -1", "--fail-ulp -3",
                             "--warn-ulp x"}) {
    const CliRun run = shadeproof_compare(a + " " + b + " " + option);
    EXPECT_EQ(run.exit_code, 2) << option << ": " << run.output;
    EXPECT_NE(run.output.find("must be"), std::string::npos) << option << ": " << run.output;
  }
  EXPECT_EQ(shadeproof_compare(a + " " + same + " --hardfail inf").exit_code, 0);
  EXPECT_EQ(shadeproof_compare(a + " " + b + " --fail 1e-6 --hardfail inf").exit_code, 1);
}

}  // namespace
