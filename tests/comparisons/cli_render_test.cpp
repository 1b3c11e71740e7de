// `shadeproof render` end to end: every refused scene gives exit code 2, a message naming the
// file, and no output; backends that cannot express a scene give 4; a missing one gives 3.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shadeproof/model/image.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(__FILE__).parent_path().parent_path().parent_path();

using shadeproof::test::CliRun;

CliRun shadeproof_render(const std::string& arguments) { return shadeproof::test::run_shadeproof("render", arguments); }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("shadeproof_cli_render_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The loader's refusal fixtures (tests/model/data/bad): the same files through the CLI.
TEST(CliRender, EveryRefusedSceneExitsTwoNamesTheFileAndWritesNothing) {
  const fs::path bad = kRoot / "tests/model/data/bad";
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(bad))
    if (entry.path().extension() == ".json") scenes.push_back(entry.path());
  ASSERT_GE(scenes.size(), 40u) << "the refusal fixtures moved: " << bad;
  const fs::path dir = fresh_dir("refused");
  for (const fs::path& scene : scenes) {
    const fs::path out = dir / (scene.stem().string() + ".exr");
    const CliRun run = shadeproof_render(quoted(scene) + " -o " + quoted(out));
    EXPECT_EQ(run.exit_code, 2) << scene.filename() << ":\n" << run.output;
    EXPECT_NE(run.output.find("error: "), std::string::npos) << scene.filename() << ": " << run.output;
    // The message names the file that is wrong: the scene, or the OBJ it refers to.
    const bool names_scene = run.output.find(scene.filename().string()) != std::string::npos;
    const bool names_obj = run.output.find(".obj") != std::string::npos;
    EXPECT_TRUE(names_scene || names_obj) << scene.filename() << ": " << run.output;
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "a refused scene left a file in " << dir;
}

TEST(CliRender, PixelBudgetIsRefusedWithTheField) {
  const fs::path dir = fresh_dir("budget");
  const fs::path out = dir / "out.exr";
  const CliRun run = shadeproof_render("--max-pixels 1000 " +
                                       quoted(kRoot / "comparisons/scenes/phong_sphere.json") +
                                       " -o " + quoted(out));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("phong_sphere.json"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("/camera"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliRender, UsageErrorsExitTwo) {
  const fs::path scene = kRoot / "comparisons/scenes/phong_sphere.json";
  EXPECT_EQ(shadeproof_render(quoted(scene)).exit_code, 2);  // no -o
  EXPECT_EQ(shadeproof_render("--backend nonsense " + quoted(scene) + " -o /tmp/x.exr").exit_code, 2);
  EXPECT_EQ(shadeproof_render("--backend fast --precision 64 " + quoted(scene) + " -o /tmp/x.exr")
                .exit_code,
            2);
  EXPECT_EQ(shadeproof_render("/nonexistent/scene.json -o /tmp/x.exr").exit_code, 2);
}

// An output that cannot be written where it is named is refused before the scene is
// rendered, naming -o, the path and the problem; the scene itself is never overwritten.
TEST(CliRender, UnwritableOutputIsRefusedBeforeRendering) {
  const fs::path dir = fresh_dir("output");
  const fs::path scene = dir / "scene.json";
  fs::copy_file(kRoot / "comparisons/scenes/flat_cube.json", scene);
  const std::string before = [&] {
    std::ifstream f(scene);
    return std::string(std::istreambuf_iterator<char>(f), {});
  }();
  const struct {
    std::string output, problem;
  } cases[] = {
      {scene.string(), "is the input"},
      {(dir / "." / "scene.json").string(), "is the input"},
      {(dir / "image.png").string(), "expected a .exr file name"},
      {(dir / "nodir" / "x.exr").string(), "does not exist"},
      {(scene / "x.exr").string(), "is not a directory"},
      {dir.string(), "is a directory"},
      {"", "empty path"},
  };
  for (const auto& c : cases) {
    const CliRun run = shadeproof_render("--backend fast " + quoted(scene) + " -o " + quoted(fs::path(c.output)));
    EXPECT_EQ(run.exit_code, 2) << c.output << ":\n" << run.output;
    EXPECT_NE(run.output.find("error: -o: " + c.output), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(c.problem), std::string::npos) << c.output << ": " << run.output;
    EXPECT_EQ(run.output.find("fast: "), std::string::npos) << "rendered first: " << run.output;
  }
  std::ifstream f(scene);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), before);
  // The same name in upper case is an EXR name.
  EXPECT_EQ(shadeproof_render("--backend fast -q " + quoted(scene) + " -o " + quoted(dir / "A.EXR"))
                .exit_code,
            0);
}

// Unknown subcommands are named; numbers out of their domain are refused with the option.
TEST(CliRender, UnknownSubcommandsAndOutOfDomainNumbers) {
  for (const char* word : {"bogus", "convergence --help"}) {
    const CliRun run = shadeproof::test::run_shadeproof(word, "");
    EXPECT_EQ(run.exit_code, 2) << word << ": " << run.output;
    EXPECT_NE(run.output.find("unknown subcommand '" + std::string(word).substr(0, std::string(word).find(' '))),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("render, compare, run"), std::string::npos) << run.output;
  }
  const std::string scene = quoted(kRoot / "comparisons/scenes/flat_cube.json");
  for (const std::string& option :
       {std::string("--max-pixels -1"), std::string("--backend povray --timeout 0"),
        std::string("--backend povray --timeout -1"), std::string("--backend povray --timeout inf")}) {
    const CliRun run = shadeproof_render(option + " " + scene + " -o /tmp/x.exr");
    EXPECT_EQ(run.exit_code, 2) << option << ": " << run.output;
    const std::string name = option.substr(option.rfind("--"), option.rfind(' ') - option.rfind("--"));
    EXPECT_NE(run.output.find(name + ": must be"), std::string::npos) << option << ": " << run.output;
    EXPECT_LT(run.output.size(), 200u) << run.output;
  }
  // run takes render's --timeout for its --time-limit (the range check speaks of the option).
  const CliRun run = shadeproof::test::run_shadeproof("run", "--timeout 0 --out /tmp/never");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--time-limit"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("not expected"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists("/tmp/never"));
}

TEST(CliRender, ReferenceWritesEveryChannelAndMetadata) {
  const fs::path dir = fresh_dir("reference");
  const fs::path out = dir / "flat_cube.exr";
  const CliRun run = shadeproof_render(
      "--precision 64 " + quoted(kRoot / "comparisons/scenes/flat_cube.json") + " -o " + quoted(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("long double (64 bits)"), std::string::npos) << run.output;
  const shadeproof::model::Image image = shadeproof::model::read_exr(out.string());
  EXPECT_EQ(image.width, 256);
  EXPECT_EQ(image.metadata.at("shadeproof:backend"), "reference");
  EXPECT_EQ(image.metadata.at("shadeproof:precision"), "64");
  EXPECT_EQ(image.metadata.at("shadeproof:visibility"), "raster");
  std::size_t covered = 0;
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    if (image.coverage[i] == 1.0f) {
      ++covered;
      EXPECT_NE(image.id[i], 0u);
    } else {
      EXPECT_EQ(image.id[i], 0u);
    }
  }
  EXPECT_GT(covered, 1000u);
}

TEST(CliRender, RasterOnlyBackendsRefuseAnalyticSpheresWithExitFour) {
  const fs::path dir = fresh_dir("not_expressible");
  const fs::path scene = kRoot / "comparisons/scenes/analytic_sphere.json";
  const CliRun fast = shadeproof_render("--backend fast " + quoted(scene) + " -o " + quoted(dir / "f.exr"));
  EXPECT_EQ(fast.exit_code, 4) << fast.output;
  const CliRun raster = shadeproof_render("--visibility raster " + quoted(scene) + " -o " +
                                          quoted(dir / "r.exr"));
  EXPECT_EQ(raster.exit_code, 4) << raster.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

// A checker texture (raster-expressible otherwise): the fast path refuses it, naming the term.
TEST(CliRender, FastRefusesACheckerTextureWithExitFour) {
  const fs::path dir = fresh_dir("fast_checker");
  const fs::path scene = dir / "checker.json";
  std::ofstream(scene) << R"({
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
               "width": 32, "height": 32},
    "materials": {"floor": {"diffuse": [0.8, 0.8, 0.8],
                            "texture": {"type": "checker", "colors": [[1, 1, 1], [0, 0, 0]]}}},
    "objects": [{"shape": {"type": "cube"}, "material": "floor"}]
  })";
  const CliRun fast = shadeproof_render("--backend fast " + quoted(scene) + " -o " +
                                        quoted(dir / "f.exr"));
  EXPECT_EQ(fast.exit_code, 4) << fast.output;
  EXPECT_NE(fast.output.find("/materials/floor/texture: material 'floor'"), std::string::npos)
      << fast.output;
  EXPECT_NE(fast.output.find("checker texture"), std::string::npos) << fast.output;
  EXPECT_FALSE(fs::exists(dir / "f.exr"));
  // The reference draws it.
  const CliRun reference = shadeproof_render(quoted(scene) + " -o " + quoted(dir / "r.exr"));
  EXPECT_EQ(reference.exit_code, 0) << reference.output;
}

TEST(CliRender, MissingPovrayIsUnavailableNotAPass) {
  const fs::path dir = fresh_dir("povray_missing");
  const CliRun run = shadeproof_render(
      "--backend povray --povray /nonexistent/povray " +
      quoted(kRoot / "comparisons/scenes/analytic_sphere.json") + " -o " + quoted(dir / "p.exr"));
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
