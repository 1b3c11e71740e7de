// The fast path is deterministic: on every Highway target this CPU runs, in both modes, each
// channel (R, G, B, A, Z, id) is bit-identical with 1, 2 and 8 threads, on a repeated frame
// and from a Renderer that rendered another scene in between (its kept working memory must
// not leak into the next frame). (The reference renderer's: tests/render/determinism_test.cpp.)
#include "test_scenes.hpp"

#include "../common/image_bits.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <string>
#include <vector>

namespace shadeproof::fast::testing {
namespace {

// Standard scenes the fast path can express, at 160x96: 3x2 tiles of 64 pixels, so that the
// threads share the frame. Meshes of every generator, an OBJ, eight lights, Cook-Torrance,
// an environment.
std::vector<model::Scene> standard_scenes() {
  std::vector<model::Scene> out;
  for (const char* name : {"eight_lights", "obj_mesh", "cook_torrance_ggx", "environment_refract"}) {
    out.push_back(model::load_scene(std::string(SHADEPROOF_SCENE_DIR) + "/" + name + ".json"));
    out.back().camera.width = 160;
    out.back().camera.height = 96;
  }
  return out;
}

Options with(Target target, Mode mode, int threads) {
  Options o;
  o.target = target;
  o.mode = mode;
  o.threads = threads;
  return o;
}

class Determinism : public TargetTest {};

TEST_P(Determinism, EveryChannelIsIdenticalForAnyThreadCountAndFrame) {
  const std::vector<model::Scene> scenes = standard_scenes();
  for (const Mode mode : {Mode::accurate, Mode::fast}) {
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      SCOPED_TRACE(scenes[k].name + (mode == Mode::fast ? ", fast mode" : ", accurate mode"));
      const model::Image one = render(scenes[k], with(GetParam(), mode, 1));
      for (const int threads : {2, 8, 8})
        EXPECT_EQ(shadeproof::testing::first_bit_difference(
                      one, render(scenes[k], with(GetParam(), mode, threads))), "")
            << threads << " threads";
      // The same frame after another scene, through one Renderer and one image.
      Renderer renderer;
      model::Image image;
      renderer.render_into(scenes[(k + 1) % scenes.size()], with(GetParam(), mode, 8), image);
      renderer.render_into(scenes[k], with(GetParam(), mode, 8), image);
      EXPECT_EQ(shadeproof::testing::first_bit_difference(one, image), "") << "after another scene";
    }
  }
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(Determinism);

}  // namespace
}  // namespace shadeproof::fast::testing
