// Reusing kept reference renders (RunOptions::reuse_dir): taken when the scene file and the
// configuration are the same, refused (and rendered anew) when the scene file changed, never
// for a backend under test.
#if __has_include("shadeproof/harness/reuse.hpp")
#include "shadeproof/harness/reuse.hpp"

#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/harness/summary_json.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

const char* kGate = R"({"version": 1, "why": "test", "default": {"why": "d", "pairs": [
  {"a": "cmd-half", "b": "reference-24", "fail": 1, "allow-coverage": 100000,
   "why": "any image"}]}})";

RunOptions options_for(const fs::path& suite, const fs::path& out) {
  RunOptions o;
  o.suite_dir = suite.string();
  o.out_dir = out.string();
  o.backends = {"reference-24"};
  o.commands = {testing::constant_backend("half", "0.5")};
  o.plot = false;
  o.progress = false;
  o.keep_images = true;
  return o;
}

const RenderRecord& render_of(const SceneRecord& scene, const std::string& configuration) {
  for (const RenderRecord& r : scene.renders)
    if (r.configuration == configuration) return r;
  throw std::runtime_error("no render " + configuration);
}

TEST(HarnessReuse, SameSceneReusedEditedSceneRenderedAnew) {
  if (!comparison_available()) GTEST_SKIP() << "no comparison library in this build";
  const fs::path dir = testing::make_temp_dir("reuse");
  const fs::path suite = testing::write_tiny_suite(dir / "suite", kGate);
  ASSERT_EQ(run_suite(options_for(suite, dir / "first")), model::kExitOk);
  const Summary first = read_summary((dir / "first" / "summary.json").string());

  // alpha_flat edited (another light position): its renders are not reused.
  std::string edited = testing::tiny_scene("alpha_flat", "flat", false);
  edited.replace(edited.find("[3.0, 4.0, 5.0]"), 15, "[3.0, 4.0, 6.0]");
  write_text_file((suite / "alpha_flat.json").string(), edited);

  RunOptions again = options_for(suite, dir / "second");
  again.reuse_dir = (dir / "first").string();
  ASSERT_EQ(run_suite(again), model::kExitOk);
  const Summary second = read_summary((dir / "second" / "summary.json").string());
  ASSERT_EQ(second.scenes.size(), 3u);
  for (const SceneRecord& scene : second.scenes) {
    for (const char* c : {"truth", "reference-24"}) {
      const RenderRecord& r = render_of(scene, c);
      EXPECT_EQ(r.status, RenderStatus::rendered) << scene.name << "/" << c;
      if (scene.name == "alpha_flat") {
        EXPECT_NE(r.reason.find("another scene file or configuration"), std::string::npos)
            << r.reason;
      } else {
        EXPECT_EQ(r.reason, "reused from " + again.reuse_dir) << scene.name << "/" << c;
        // The image is the one kept: the same error against the truth, the same timing.
        const RenderRecord& was = render_of(first.scenes[&scene - second.scenes.data()], c);
        EXPECT_EQ(r.timing.median, was.timing.median);
        if (r.error && was.error) {
          EXPECT_EQ(r.error->at("max_abs"), was.error->at("max_abs"));
        }
      }
    }
    EXPECT_EQ(render_of(scene, "cmd-half").reason.find("reused"), std::string::npos)
        << "a backend under test is never reused";
  }
  fs::remove_all(dir);
}

TEST(HarnessReuse, KeyCoversSceneBytesAndConfiguration) {
  const fs::path dir = testing::make_temp_dir("reuse-key");
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  write_text_file(a, "{\"x\": 1}");
  write_text_file(b, "{\"x\": 2}");
  Configuration c;
  c.name = "truth";
  c.precision_bits = 113;
  Configuration other = c;
  other.inputs_float32 = true;
  EXPECT_EQ(render_key(a, c), render_key(a, c));
  EXPECT_EQ(render_key(a, c).size(), 16u);
  EXPECT_NE(render_key(a, c), render_key(b, c));
  EXPECT_NE(render_key(a, c), render_key(a, other));
  fs::remove_all(dir);
}

TEST(HarnessReuse, MissingDirectoryIsRefused) {
  const fs::path dir = testing::make_temp_dir("reuse-missing");
  const fs::path suite = testing::write_tiny_suite(dir / "suite", kGate);
  RunOptions o = options_for(suite, dir / "out");
  o.reuse_dir = (dir / "nowhere").string();
  try {
    run_suite(o);
    FAIL() << "accepted a missing --reuse directory";
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "--reuse");
    EXPECT_NE(e.problem().find("no such directory"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shadeproof::harness
#endif
