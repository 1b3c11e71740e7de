// `render` and `run` on scenes the loader must refuse, or survive, end to end: exit 2 naming
// the file and the field (or OBJ line) for a field of the wrong type, a mesh over the
// triangle budget, a number outside its documented range, a zero normal; exit 0 for an OBJ
// with CR line endings. Nothing is written for a refused scene.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using shadeproof::test::CliRun;
using shadeproof::test::run_shadeproof;

const char* kCamera =
    R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
                 "width": 16, "height": 16})";

std::string scene_with(const std::string& material, const std::string& shape,
                       const std::string& normals = "vertex") {
  return std::string("{") + kCamera + R"(, "lights": [{"type": "point", "position": [1, 2, 4]}],
    "materials": {"m": )" + material + R"(},
    "objects": [{"shape": )" + shape + R"(, "material": "m", "normals": ")" + normals + R"("}]})";
}

struct BadScene {
  const char* name;
  std::string json;
  std::string where;    // the pointer, or "line N" of the OBJ file
  std::string problem;  // a part of the message
};

const std::string kMaterial = R"({"diffuse": [0.8, 0.8, 0.8], "specular": [0.5, 0.5, 0.5]})";
const std::string kCube = R"({"type": "cube"})";

const BadScene kBadScenes[] = {
    {"type_number", scene_with(kMaterial, R"({"type": 3})"), "/objects/0/shape/type", "got number"},
    {"type_null", scene_with(kMaterial, R"({"type": null})"), "/objects/0/shape/type", "got null"},
    {"type_array", scene_with(kMaterial, R"({"type": ["obj"]})"), "/objects/0/shape/type", "got array"},
    {"budget", scene_with(kMaterial, R"({"type": "uv_sphere", "stacks": 65536, "slices": 65536})"),
     "/objects/0/shape", "over the scene's budget of 16777216"},
    {"ior", scene_with(R"({"refract": 0.5, "ior": 1e300})", kCube), "/materials/m/ior",
     "must be in [0.01, 100]"},
    {"ct_ior", scene_with(R"({"specular_model": "cook_torrance", "cook_torrance": {"ior": 1e-300}})", kCube),
     "/materials/m/cook_torrance/ior", "must be in [0.01, 100]"},
    {"shininess", scene_with(R"({"shininess": 1e308})", kCube), "/materials/m/shininess",
     "must be in [0, 1e+06]"},
    {"roughness",
     scene_with(R"({"specular_model": "cook_torrance", "cook_torrance": {"roughness": 1e-300}})", kCube),
     "/materials/m/cook_torrance/roughness", "must be in [0.001, 1]"},
    {"zero_normal", scene_with(kMaterial, R"({"type": "obj", "path": "zero_normal.obj"})", "file"),
     "line 4", "a normal must not be zero"},
};

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("shadeproof_cli_scene_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "zero_normal.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n";
  return dir;
}

TEST(CliSceneInput, RenderRefusesWithFileFieldAndProblem) {
  const fs::path dir = fresh_dir("render");
  for (const BadScene& bad : kBadScenes) {
    SCOPED_TRACE(bad.name);
    const fs::path scene = dir / (std::string(bad.name) + ".json");
    std::ofstream(scene) << bad.json;
    for (const char* backend : {"reference", "fast"}) {
      const CliRun run = run_shadeproof("render", scene.string() + " --backend " + backend +
                                                      " -o " + (dir / "out.exr").string());
      EXPECT_EQ(run.exit_code, 2) << run.output;
      const std::string file = bad.where.starts_with("line") ? (dir / "zero_normal.obj").string()
                                                             : scene.string();
      EXPECT_NE(run.output.find(file + ": " + bad.where + ": "), std::string::npos) << run.output;
      EXPECT_NE(run.output.find(bad.problem), std::string::npos) << run.output;
      EXPECT_FALSE(fs::exists(dir / "out.exr"));
    }
  }
}

// `run` loads every scene before it renders one: a refused scene stops it with exit 2 and
// the same message, never an internal error.
TEST(CliSceneInput, RunRefusesASuiteWithABadScene) {
  const fs::path dir = fresh_dir("run");
  const BadScene& bad = kBadScenes[0];
  std::ofstream(dir / "bad.json") << bad.json;
  std::ofstream(dir / "gate.json") << R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": []}})";
  const CliRun run = run_shadeproof("run", "-q --suite " + dir.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find((dir / "bad.json").string() + ": " + bad.where + ": "), std::string::npos)
      << run.output;
}

// Classic Mac line endings (CR only) crashed the OBJ loader.
TEST(CliSceneInput, ObjWithCarriageReturnLineEndingsRenders) {
  const fs::path dir = fresh_dir("cr");
  std::ofstream(dir / "cr.obj", std::ios::binary)
      << "v -1 -1 0\rv 1 -1 0\rv 0 1 0\rvn 0 0 1\rf 1//1 2//1 3//1\r";
  std::ofstream(dir / "cr.json") << scene_with(kMaterial, R"({"type": "obj", "path": "cr.obj"})", "file");
  const CliRun run = run_shadeproof("render", (dir / "cr.json").string() + " -q -o " + (dir / "cr.exr").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "cr.exr"));
}

}  // namespace
