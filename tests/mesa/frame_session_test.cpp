// FrameSession (gl_frame.hpp): a session made once draws the same frame every time, equal to
// render_frame's, also when another session draws in between (each draws in its own context).
// Run in a child process with llvmpipe, as the backend runs it: Mesa's driver state must not
// live in the test process, whose other tests fork.
#include "shadeproof/model/process.hpp"
#include "gl_frame.hpp"

#include "shadeproof/mesa/mesa_backend.hpp"
#include "shadeproof/model/scene_io.hpp"
#include "shadeproof/model/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <cstdio>
#include <string>

namespace shadeproof::mesa::detail {
namespace {

model::Scene scene(const char* name) {
  return model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/" + name + ".json");
}

// Which of the image's channels differ from the expected image's, or "" when none do.
std::string differences(const model::Image& expected, const model::Image& image) {
  std::string out;
  if (image.r != expected.r || image.g != expected.g || image.b != expected.b) out += " colour";
  if (image.coverage != expected.coverage) out += " coverage";
  if (image.id != expected.id) out += " id";
  if (image.depth != expected.depth) out += " depth";
  return out;
}

bool covers_anything(const model::Image& image) {
  for (float c : image.coverage)
    if (c > 0) return true;
  return false;
}

// In the child: 0 when every check holds, else 1 with what failed on stderr.
int check_sessions() {
  // Per-pixel GLSL lighting (eight lights) and fixed-function lighting (Gouraud).
  const model::Scene first = scene("eight_lights"), second = scene("gouraud_sphere");
  Log log;
  FrameSession a(first, choose_programs(first, {}), {}, {}, log);
  FrameSession b(second, choose_programs(second, {}), {}, {}, log);
  a.draw();
  const model::Image a1 = a.read_back();
  b.draw();
  const model::Image b1 = b.read_back();
  a.draw();
  const model::Image a2 = a.read_back();
  std::vector<float> rgba;
  a.read_colour(rgba);
  Log frame_log;
  const model::Image once = render_frame(first, choose_programs(first, {}), {}, {}, frame_log);
  int failures = 0;
  auto expect = [&](bool ok, const std::string& what) {
    if (!ok) std::fprintf(stderr, "%s\n", what.c_str()), ++failures;
  };
  expect(covers_anything(a1) && covers_anything(b1), "a session drew nothing");
  expect(differences(a1, b1) != "", "two scenes' sessions drew the same image");
  expect(differences(a1, a2) == "", "the second frame differs in" + differences(a1, a2));
  expect(differences(a1, once) == "", "render_frame differs in" + differences(a1, once));
  bool colour_equal = rgba.size() == 4 * a1.pixel_count();
  for (std::size_t k = 0; colour_equal && k < a1.pixel_count(); ++k)
    colour_equal = rgba[4 * k] == a1.r[k] && rgba[4 * k + 1] == a1.g[k] && rgba[4 * k + 2] == a1.b[k];
  expect(colour_equal, "read_colour differs from read_back's colour");
  return failures == 0 ? 0 : 1;
}

TEST(FrameSession, DrawsTheSameFrameEveryTimeInItsOwnContext) {
  model::TempDir dir("shadeproof-mesa-test");
  model::ProcessOptions o;
  o.stderr_path = (dir.path() / "stderr.txt").string();
  o.time_limit_seconds = 120;
  const model::ProcessResult result = model::run_forked(
      [] {
        setenv("GALLIUM_DRIVER", "llvmpipe", 1);
        setenv("LP_NUM_THREADS", "1", 1);
        return check_sessions();
      },
      o);
  std::ifstream err(o.stderr_path);
  const std::string said((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(result.started) << result.start_error;
  ASSERT_FALSE(result.timed_out);
  EXPECT_EQ(result.signal, 0) << said;
  EXPECT_EQ(result.exit_code, 0) << said;
}

}  // namespace
}  // namespace shadeproof::mesa::detail
