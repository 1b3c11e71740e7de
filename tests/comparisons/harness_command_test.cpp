// The cmd backend: splitting without a shell, substitution, exit codes, stderr, time limit.
#if __has_include("shadeproof/harness/command_backend.hpp")
#include "shadeproof/harness/command_backend.hpp"

#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/backends.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <gtest/gtest.h>

namespace shadeproof::harness {
namespace {

using Words = std::vector<std::string>;

TEST(HarnessCommand, SplitsLikeAShellWithoutExpanding) {
  EXPECT_EQ(split_command("render  {scene}\t-o {out}"), (Words{"render", "{scene}", "-o", "{out}"}));
  EXPECT_EQ(split_command("a 'b c' \"d \\\" e\" f\\ g '$HOME' *"),
            (Words{"a", "b c", "d \" e", "f g", "$HOME", "*"}));
  EXPECT_EQ(split_command("x'y'\"z\""), (Words{"xyz"}));
  EXPECT_EQ(split_command("a ''"), (Words{"a", ""}));
  EXPECT_THROW(split_command("a 'b"), model::InputError);
  EXPECT_THROW(split_command("a \"b"), model::InputError);
  EXPECT_THROW(split_command("   "), model::InputError);
}

TEST(HarnessCommand, SubstitutesEveryPlaceholder) {
  EXPECT_EQ(substitute({"r", "--in={scene}", "{out}", "{scene}{scene}"}, "s.json", "o.exr"),
            (Words{"r", "--in=s.json", "o.exr", "s.jsons.json"}));
}

TEST(HarnessCommand, ExitCodeAndStderr) {
  const auto r = run_command(
      {testing::python3(), "-c", "import sys; print('out'); sys.stderr.write('boom\\n'); sys.exit(3)"},
      30.0);
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.stderr_text, "boom");
}

TEST(HarnessCommand, TimeLimitKillsTheProgram) {
  const auto r = run_command({testing::python3(), "-c", "import time; time.sleep(60)"}, 0.3);
  EXPECT_TRUE(r.timed_out);
  EXPECT_LT(r.seconds, 10.0);
}

TEST(HarnessCommand, MissingProgramIsReportedNotRun) {
  const auto r = run_command({"/nonexistent/renderer", "x"}, 5.0);
  EXPECT_FALSE(r.started);
  EXPECT_NE(r.error.find("/nonexistent/renderer"), std::string::npos);
}

Configuration command(const std::string& value) {
  return make_configurations({}, 113, {value}).back();
}

TEST(HarnessCommand, ExampleRendererAsABackend) {
  const auto dir = testing::make_temp_dir("cmd");
  write_text_file((dir / "s.json").string(), testing::tiny_scene("s", "flat", false));
  write_text_file((dir / "t.json").string(), testing::tiny_scene("t", "flat", true));
  const model::Scene scene = model::load_scene((dir / "s.json").string());
  RenderRequest request;
  request.scene = &scene;
  request.scene_path = (dir / "s.json").string();
  request.output_path = (dir / "out.exr").string();
  request.repeat = 3;
  const auto c = command(testing::constant_backend("x", "0.25"));
  const RenderOutcome done = render_configuration(c, request);
  ASSERT_EQ(done.status, RenderStatus::rendered) << done.reason;
  ASSERT_EQ(done.image.width, 32);
  ASSERT_EQ(done.image.height, 32);
  EXPECT_EQ(done.image.r[100], 0.25f);
  EXPECT_EQ(done.image.coverage[100], 1.0f);
  EXPECT_EQ(done.timing.repeats, 3);
  EXPECT_LE(done.timing.min, done.timing.median);
  EXPECT_LE(done.timing.median, done.timing.max);

  // Exit code 4: not expressible, skipped with the program's stderr as the reason.
  request.scene_path = (dir / "t.json").string();
  const RenderOutcome refused = render_configuration(c, request);
  EXPECT_EQ(refused.status, RenderStatus::skipped);
  EXPECT_NE(refused.reason.find("cannot trace rays"), std::string::npos) << refused.reason;

  // Any other failure is a failed render, with the exit code.
  const auto broken = command("cmd:" + testing::python3() + " -c \"import sys; sys.exit(7)\" {scene} {out}");
  const RenderOutcome failed = render_configuration(broken, request);
  EXPECT_EQ(failed.status, RenderStatus::failed);
  EXPECT_NE(failed.reason.find("exit code 7"), std::string::npos) << failed.reason;
  std::filesystem::remove_all(dir);
}

// The net under every backend: an image with a NaN or -inf colour is a failed render, never
// compared (a NaN compares as no error at all under some metrics). +inf is the float32
// rounding of a value beyond 3.4e38: a render like any other, for the comparison to judge.
TEST(HarnessCommand, NonFiniteColourIsAFailedRender) {
  const auto dir = testing::make_temp_dir("cmd-nan");
  write_text_file((dir / "s.json").string(), testing::tiny_scene("s", "flat", false));
  const model::Scene scene = model::load_scene((dir / "s.json").string());
  RenderRequest request;
  request.scene = &scene;
  request.scene_path = (dir / "s.json").string();
  request.output_path = (dir / "out.exr").string();
  for (const char* value : {"nan", "-inf"}) {
    const RenderOutcome done = render_configuration(command(testing::constant_backend("x", value)),
                                                    request);
    EXPECT_EQ(done.status, RenderStatus::failed) << value;
    EXPECT_NE(done.reason.find("1024 pixels have a NaN or -inf colour, the first at x 0, y 0"),
              std::string::npos)
        << done.reason;
  }
  const RenderOutcome overflow =
      render_configuration(command(testing::constant_backend("x", "inf")), request);
  EXPECT_EQ(overflow.status, RenderStatus::rendered) << overflow.reason;
  std::filesystem::remove_all(dir);
}

TEST(HarnessTiming, MedianMinMax) {
  const Timing odd = timing_of({3.0, 1.0, 2.0});
  EXPECT_EQ(odd.median, 2.0);
  EXPECT_EQ(odd.min, 1.0);
  EXPECT_EQ(odd.max, 3.0);
  EXPECT_EQ(odd.repeats, 3);
  EXPECT_EQ(timing_of({4.0, 1.0, 2.0, 10.0}).median, 3.0);
}

}  // namespace
}  // namespace shadeproof::harness
#endif
