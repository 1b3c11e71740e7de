// Helpers shared by the model tests: a minimal valid scene as JSON, loading it, and
// asserting a refusal's pointer and problem.
#pragma once

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace shadeproof::model::testing {

using nlohmann::json;

inline const std::string kData = SHADEPROOF_MODEL_TEST_DATA;

// One camera, one material "white", one cube: the smallest scene the format accepts.
inline json minimal_scene() {
  return json::parse(R"({
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
               "width": 64, "height": 48},
    "materials": {"white": {"diffuse": [0.8, 0.8, 0.8]}},
    "objects": [{"shape": {"type": "cube"}, "material": "white"}]
  })");
}

// `scene` with the value at `pointer` replaced (or added).
inline json with(json scene, const std::string& pointer, const json& value) {
  scene[json::json_pointer(pointer)] = value;
  return scene;
}

// OBJ paths resolve against tests/model/data/good, as for the fixtures there.
inline Scene parse(const json& scene, const LoadOptions& options = {},
                   LoadStats* stats = nullptr) {
  return parse_scene(scene.dump(), "test.json", kData + "/good", options, stats);
}

// The refusal of `text`: its file is "test.json", its pointer `where`, and its problem
// contains `problem`.
inline void expect_refused_text(const std::string& text, const std::string& where,
                                const std::string& problem, const LoadOptions& options = {}) {
  try {
    parse_scene(text, "test.json", kData + "/good", options);
    ADD_FAILURE() << "accepted; expected refusal at " << where << ": " << problem;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.json");
    EXPECT_EQ(e.where(), where) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos)
        << "problem '" << e.problem() << "' lacks '" << problem << "'";
  }
}
inline void expect_refused(const json& scene, const std::string& where,
                           const std::string& problem, const LoadOptions& options = {}) {
  expect_refused_text(scene.dump(), where, problem, options);
}

}  // namespace shadeproof::model::testing
