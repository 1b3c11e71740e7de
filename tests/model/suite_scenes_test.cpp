// Every scene of the suite (comparisons/scenes/*.json) loads.
#include "test_support.hpp"

#include <filesystem>
#include <fstream>

namespace shadeproof::model::testing {
namespace {

TEST(SuiteScenes, EverySceneLoads) {
  const std::filesystem::path dir = SHADEPROOF_SUITE_SCENES;
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " does not exist";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    // A file with none of a scene's required keys (the gate list) is not a scene.
    std::ifstream in(entry.path());
    const json document = json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (document.is_object() && !document.contains("camera") &&
        !document.contains("materials") && !document.contains("objects"))
      continue;
    SCOPED_TRACE(entry.path().string());
    try {
      const Scene s = load_scene(entry.path().string());
      EXPECT_GT(primitive_count(s), 0u);
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

}  // namespace
}  // namespace shadeproof::model::testing
