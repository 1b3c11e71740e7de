// The povray configuration of `shadeproof run`: its pairs are skipped as unavailable (never
// passed) when the executable is missing, --require povray refuses the run, a scene with a
// term POV-Ray cannot express is skipped with that term, and a tiny suite runs end to end.
#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/backends.hpp"
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/harness/summary_json.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;
using testing::make_temp_dir;
using testing::tiny_scene;

// 0.566 of each value's own step: half a 16-bit step of its exposure plus 1e-6 of the
// exposure's full scale (docs/povray.md, "Exposures").
const char* kGate = R"({"version": 1, "why": "povray against the raycast truth",
  "default": {"why": "each scene", "pairs": [
    {"a": "povray", "b": "reference-raycast", "fail-steps": 0.566,
     "allow-coverage": 0, "why": "16-bit quantisation at each value's exposure, float colours"}]}})";

// 16×16: POV-Ray costs ~0.7 s per render whatever the size.
std::string small_scene(const std::string& name, const std::string& shading) {
  std::string text = tiny_scene(name, shading, false);
  for (const std::string key : {"\"width\": 32", "\"height\": 32"}) {
    const auto at = text.find(key);
    text.replace(at, key.size(), key.substr(0, key.size() - 2) + "16");
  }
  return text;
}

class HarnessPovray : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("povray");
    fs::create_directories(dir_ / "suite");
    // Flat shading lit once at p0 under a point light: POV-Ray cannot express it.
    write_text_file((dir_ / "suite" / "alpha_flat.json").string(), small_scene("alpha_flat", "flat"));
    write_text_file((dir_ / "suite" / "beta_phong.json").string(), small_scene("beta_phong", "phong"));
    write_text_file((dir_ / "suite" / "gate.json").string(), kGate);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunOptions options(const std::string& out, const std::string& executable) const {
    RunOptions o;
    o.suite_dir = (dir_ / "suite").string();
    o.out_dir = (dir_ / out).string();
    o.backends = {"povray"};
    o.povray_executable = executable;
    o.plot = false;
    o.progress = false;
    o.threads = 2;
    return o;
  }

  fs::path dir_;
};

const PairRecord& povray_pair(const Summary& s, const std::string& scene) {
  for (const SceneRecord& r : s.scenes)
    if (r.name == scene)
      for (const PairRecord& p : r.pairs)
        if (p.a == "povray") return p;
  throw std::runtime_error("no povray pair for " + scene);
}

TEST_F(HarnessPovray, MissingExecutableSkipsItsPairsAsUnavailable) {
  const int code = run_suite(options("out", (dir_ / "no-such-povray").string()));
  EXPECT_EQ(code, 0);  // a skip is reported, not failed…
  const Summary s = read_summary((dir_ / "out" / "summary.json").string());
  EXPECT_EQ(s.totals.passed, 0);  // …and never passed
  EXPECT_EQ(s.totals.skipped, 2);
  for (const char* scene : {"alpha_flat", "beta_phong"}) {
    const PairRecord& p = povray_pair(s, scene);
    EXPECT_EQ(p.verdict, Verdict::skipped) << scene;
    EXPECT_NE(p.reason.find("unavailable"), std::string::npos) << scene << ": " << p.reason;
    EXPECT_NE(p.reason.find("no-such-povray"), std::string::npos) << p.reason;
  }
  // The reports show the pair kind with its skips (not hidden among passes).
  const std::string md = read_text_file((dir_ / "out" / "report.md").string());
  EXPECT_NE(md.find("| povray vs reference-raycast | 0 | 0 | 0 | 2 | reference-raycast skipped"),
            std::string::npos) << md;
  const std::string html = read_text_file((dir_ / "out" / "report.html").string());
  EXPECT_NE(html.find("<td class=l>povray vs reference-raycast</td><td>0</td><td>0</td><td>0</td>"
                      "<td>2</td>"), std::string::npos);
}

TEST_F(HarnessPovray, RequireRefusesAMissingExecutableBeforeRendering) {
  RunOptions o = options("req", (dir_ / "no-such-povray").string());
  o.require = {"povray"};
  EXPECT_THROW(run_suite(o), model::BackendUnavailable);
  EXPECT_FALSE(fs::exists(dir_ / "req" / "summary.json"));
}

TEST_F(HarnessPovray, TinySuiteEndToEnd) {
  std::string why;
  if (!povray_available("povray", &why)) GTEST_SKIP() << "povray unavailable: " << why;
  const int code = run_suite(options("run", "povray"));
  const Summary s = read_summary((dir_ / "run" / "summary.json").string());
  // Not expressible: skipped with the term, and neither POV-Ray nor the raycast rendered.
  const PairRecord& flat = povray_pair(s, "alpha_flat");
  EXPECT_EQ(flat.verdict, Verdict::skipped);
  EXPECT_NE(flat.reason.find("not expressible"), std::string::npos) << flat.reason;
  EXPECT_NE(flat.reason.find("flat"), std::string::npos) << flat.reason;
  // Expressible: rendered, compared with the raycast truth, within the 16-bit bound, with
  // the same coverage (POV-Ray's alpha) — and the image is not empty.
  const PairRecord& phong = povray_pair(s, "beta_phong");
  EXPECT_EQ(phong.verdict, Verdict::pass) << (phong.failures.empty() ? phong.reason : phong.failures[0]);
  EXPECT_EQ(phong.metrics.at("coverage_only_a") + phong.metrics.at("coverage_only_b"), 0.0);
  EXPECT_GT(phong.metrics.at("compared_pixels"), 50.0);  // the cube's covered pixels
  EXPECT_LE(phong.metrics.at("max_abs"), 8.63e-6);
  EXPECT_LE(phong.metrics.at("max_steps"), 0.566);
  EXPECT_GT(phong.metrics.at("max_steps"), 0.0);
  EXPECT_EQ(code, 0);
  for (const SceneRecord& r : s.scenes) {
    for (const RenderRecord& render : r.renders) {
      if (r.name == "alpha_flat" && render.configuration != "truth") {
        EXPECT_EQ(render.status, RenderStatus::skipped) << render.configuration;
      }
      if (r.name == "beta_phong") {
        EXPECT_EQ(render.status, RenderStatus::rendered) << render.configuration;
        // Each render's error against the truth of its own visibility: POV-Ray against the
        // raycast truth (a figure of its shading, not of raster silhouettes), and
        // reference-raycast is a truth itself.
        if (render.configuration == "povray") {
          EXPECT_EQ(render.error_against, "reference-raycast");
          ASSERT_TRUE(render.error.has_value());
          EXPECT_LE(render.error->at("max_abs"), 8.63e-6);
          EXPECT_EQ(render.error->at("coverage_only_a") + render.error->at("coverage_only_b"), 0.0);
        }
        if (render.configuration == "reference-raycast") {
          EXPECT_EQ(render.error_against, "");
          EXPECT_FALSE(render.error.has_value());
        }
        if (render.configuration == "truth") {
          EXPECT_EQ(render.error_against, "");
        }
      }
    }
  }
}

}  // namespace
}  // namespace shadeproof::harness
