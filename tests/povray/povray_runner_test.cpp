// The runner's failure paths: povray missing, failing on bad SDL, hanging; and the temporary
// directory removed in every case.
#include "povray_test_util.hpp"
#include "scene_fixture.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace shadeproof::povray::test {
namespace {

namespace fs = std::filesystem;

// A private TMPDIR for one test: the runner's temporary directories go there, so the test can
// see that none is left behind. Restores the previous TMPDIR.
class PrivateTmp {
 public:
  PrivateTmp() {
    const char* old = std::getenv("TMPDIR");
    if (old) old_ = old;
    had_old_ = old != nullptr;
    std::string pattern = (fs::temp_directory_path() / "povray-test-XXXXXX").string();
    EXPECT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    setenv("TMPDIR", root_.c_str(), 1);
  }
  ~PrivateTmp() {
    if (had_old_) setenv("TMPDIR", old_.c_str(), 1);
    else unsetenv("TMPDIR");
    fs::remove_all(root_);
  }
  const fs::path& root() const { return root_; }
  bool empty() const { return fs::is_empty(root_); }
  std::string listing() const {
    std::string names;
    for (const auto& entry : fs::recursive_directory_iterator(root_))
      names += entry.path().string() + "\n";
    return names;
  }

 private:
  fs::path root_;
  std::string old_;
  bool had_old_ = false;
};

TEST(PovrayRunner, MissingExecutableIsUnavailable) {
  PrivateTmp tmp;
  Options options;
  options.executable = "/nonexistent/povray";
  std::string why;
  EXPECT_FALSE(available(options, &why));
  EXPECT_NE(why.find("/nonexistent/povray"), std::string::npos) << why;
  EXPECT_THROW(render(tiny_scene(), options), model::BackendUnavailable);
  EXPECT_THROW(run_sdl("#version 3.7;\n", 2, 2, OutputFormat::png16, options),
               model::BackendUnavailable);
  EXPECT_TRUE(tmp.empty()) << tmp.listing();
}

TEST(PovrayRunner, NotPovrayIsUnavailable) {
  Options options;
  options.executable = "/bin/true";  // exits 0 without a POV-Ray banner
  std::string why;
  EXPECT_FALSE(available(options, &why));
  EXPECT_NE(why.find("not POV-Ray 3.7"), std::string::npos) << why;
}

TEST(PovrayRunner, BadSdlFailsWithPovraysMessage) {
  SHADEPROOF_REQUIRE_POVRAY();
  PrivateTmp tmp;
  Log log;
  try {
    run_sdl("#version 3.7;\nsphere { <0,0,0> 1 foo }\n", 4, 4, OutputFormat::png16, Options{},
            &log);
    FAIL() << "expected IoError";
  } catch (const model::IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("line 2"), std::string::npos) << what;
    EXPECT_NE(what.find("Parse Error"), std::string::npos) << what;
  }
  EXPECT_NE(log.stderr_text.find("Parse Error"), std::string::npos);
  EXPECT_TRUE(tmp.empty()) << tmp.listing();
}

TEST(PovrayRunner, HangingProcessIsKilledAtTheLimit) {
  // The fake povray lives outside the runner's TMPDIR so that "nothing left" is checkable.
  std::string dir_pattern = (fs::temp_directory_path() / "povray-fake-XXXXXX").string();
  ASSERT_NE(mkdtemp(dir_pattern.data()), nullptr);
  PrivateTmp tmp;
  const fs::path fake = fs::path(dir_pattern) / "povray";
  {
    std::ofstream script(fake);
    script << "#!/bin/sh\nsleep 30\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  Options options;
  options.executable = fake.string();
  options.timeout_seconds = 0.5;
  const auto start = std::chrono::steady_clock::now();
  try {
    run_sdl("#version 3.7;\n", 2, 2, OutputFormat::png16, options);
    FAIL() << "expected IoError";
  } catch (const model::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("time limit"), std::string::npos) << e.what();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);  // the sleep (30 s) was killed with its shell
  EXPECT_TRUE(tmp.empty()) << tmp.listing();
  fs::remove_all(dir_pattern);
}

// Exposures 2^0, 2^-1, … until nothing covered clips: the tiny scene at exposure 2^8 (every
// light quantity ×256) reaches past 1, so it takes as many 16-bit PNG runs as its brightest
// value needs — the first exposure 2^-k where it lies below 1 is the last — and never the
// half-float EXR.
TEST(PovrayRunner, ExposuresGoOnUntilNothingClips) {
  SHADEPROOF_REQUIRE_POVRAY();
  Log log;
  model::Scene scene = at_exposure(tiny_scene(), -8);
  scene.camera.width = 32;  // 4×2 pixel centres miss the triangle
  scene.camera.height = 16;
  const auto image = render(scene, Options{}, &log);
  const int exposures = std::stoi(image.metadata.at("shadeproof:povray_exposures"));
  float brightest = 0;
  for (std::size_t k = 0; k < image.pixel_count(); ++k)
    if (image.coverage[k] != 0.0f) brightest = std::max({brightest, image.r[k], image.g[k], image.b[k]});
  ASSERT_GT(brightest, 2.0f);
  // Below 1 at 2^-(exposures − 1) (at most 65534/65535 there), clipped at the one before.
  EXPECT_LE(brightest, std::ldexp(65534.0f / 65535.0f, exposures - 1));
  EXPECT_GE(brightest, std::ldexp(65534.0f / 65535.0f, exposures - 2));
  EXPECT_EQ(log.output_format, "png16-exposures (" + std::to_string(exposures) +
                                   " exposures, 2^0 to 2^-" + std::to_string(exposures - 1) + ")");
  std::size_t runs = 0;
  for (auto at = log.command.find("+FN16"); at != std::string::npos;
       at = log.command.find("+FN16", at + 1))
    ++runs;
  EXPECT_EQ(runs, static_cast<std::size_t>(exposures));
  EXPECT_EQ(log.command.find("+FE"), std::string::npos);
  EXPECT_EQ(image.width, 32);
}

TEST(PovrayRunner, SuccessfulRenderLeavesNothingBehind) {
  SHADEPROOF_REQUIRE_POVRAY();
  PrivateTmp tmp;
  Log log;
  auto scene = tiny_scene();
  scene.materials[0].specular = {0.2, 0.2, 0.2};
  const auto image = render(scene, Options{}, &log);
  EXPECT_EQ(image.width, 4);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.metadata.at("shadeproof:coverage"), "alpha");
  EXPECT_EQ(log.output_format, "png16-exposures (1 exposure)");
  EXPECT_NE(log.version.find("3.7"), std::string::npos);
  EXPECT_NE(log.command.find("+FN16"), std::string::npos);
  EXPECT_TRUE(tmp.empty()) << tmp.listing();
}

}  // namespace
}  // namespace shadeproof::povray::test
