// Paths the CLI is given or reads in its inputs: a merged shard cannot name a file outside
// --out, no output overwrites an input (by identity), and OBJ paths stay in their folder
// unless the user lets them out. Each refusal: exit 2, the file and field named, nothing
// written or changed.
#include "cli_test_support.hpp"
#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/summary_json.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof::test;  // run_shadeproof, expect_refused, snapshot, kEmptyGate
const auto q = quote;
using nlohmann::json;

struct CliPaths : ::testing::Test {
  fs::path dir;
  void SetUp() override { dir = fresh_test_dir("shadeproof_paths_"); }
  void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    shadeproof::harness::write_text_file(path.string(), text);
  }
  // A scene whose one object is the OBJ file `obj_path` (as written in the scene).
  void write_obj_scene(const fs::path& scene, const std::string& obj_path) {
    json s = json::parse(shadeproof::harness::testing::tiny_scene("obj", "flat", false));
    s["objects"][0]["shape"] = {{"type", "obj"}, {"path", obj_path}};
    write(scene, s.dump(2));
  }
  void write_triangle(const fs::path& obj) { write(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); }
  // A shard's output folder as `run` leaves it, with summary.json changed by `edit`.
  fs::path write_shard(const std::string& name, const std::function<void(json&)>& edit) {
    shadeproof::harness::Summary s;
    s.suite = "suite";
    s.gate = "suite/gate.json";
    s.configurations = {{"truth", "the truth"}};
    shadeproof::harness::SceneRecord scene;
    scene.name = "alpha";
    scene.file = "suite/alpha.json";
    shadeproof::harness::RenderRecord r;
    r.configuration = "truth";
    r.status = shadeproof::harness::RenderStatus::rendered;
    r.preview = "scenes/alpha/truth.png";
    scene.renders.push_back(r);
    s.scenes.push_back(scene);
    json j = json::parse(shadeproof::harness::summary_to_json(s));
    edit(j);
    const fs::path shard = dir / name;
    write(shard / "summary.json", j.dump(2));
    write(shard / "scenes" / "alpha" / "truth.png", "not really a png");
    return shard;
  }
};

// Every name that becomes a path, and every image link, in a shard's summary.json.
TEST_F(CliPaths, MergedNamesAndLinksCannotLeaveTheOutputFolder) {
  const std::vector<std::pair<std::string, std::function<void(json&)>>> cases = {
      {"/scenes/0/name", [](json& j) { j["scenes"][0]["name"] = "../../x"; }},
      {"/scenes/0/name", [](json& j) { j["scenes"][0]["name"] = ".hidden"; }},
      {"/scenes/0/name", [](json& j) { j["scenes"][0]["name"] = std::string(300, 'n'); }},
      {"/configurations/0/name", [](json& j) { j["configurations"][0]["name"] = "a/b"; }},
      {"/scenes/0/renders/0/configuration",
       [](json& j) { j["scenes"][0]["renders"][0]["configuration"] = "x\ny"; }},
      {"/scenes/0/renders/0/preview",
       [](json& j) { j["scenes"][0]["renders"][0]["preview"] = "/etc/passwd"; }},
      {"/scenes/0/renders/0/image",
       [](json& j) { j["scenes"][0]["renders"][0]["image"] = "scenes/alpha/../../../x.exr"; }},
      {"/plot", [](json& j) { j["plot"] = "../error_time.png"; }},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path shard = write_shard("shard" + std::to_string(i), cases[i].second);
    const auto before = snapshot(dir);
    const CliRun run = run_shadeproof(
        "report", "--no-plot -q --merge " + q(shard) + " --out " + q(dir / ("merged" + std::to_string(i))));
    expect_refused(run, (shard / "summary.json").string(), cases[i].first);
    EXPECT_EQ(snapshot(dir), before) << cases[i].first;
  }
}

// A symbolic link in a shard's scene folder would copy whatever it points at into the report.
TEST_F(CliPaths, MergedSceneFoldersHoldOnlyFilesAndFolders) {
  const fs::path shard = write_shard("shard", [](json&) {});
  fs::create_symlink("/etc/passwd", shard / "scenes" / "alpha" / "stolen.png");
  const auto before = snapshot(dir);
  const CliRun run =
      run_shadeproof("report", "--no-plot -q --merge " + q(shard) + " --out " + q(dir / "merged"));
  expect_refused(run, "stolen.png", "symbolic link");
  EXPECT_EQ(snapshot(dir), before);
}

// "An output never overwrites an input", for every input, compared by file identity.
TEST_F(CliPaths, NoOutputOverwritesAnInput) {
  write_triangle(dir / "mesh.obj");
  fs::create_hard_link(dir / "mesh.obj", dir / "alias.exr");  // the OBJ under another name
  write_obj_scene(dir / "scene.json", "mesh.obj");
  auto before = snapshot(dir);
  expect_refused(run_shadeproof("render", q(dir / "scene.json") + " -o " + q(dir / "alias.exr")),
                 "-o", "is the input " + (dir / "mesh.obj").string());
  EXPECT_EQ(snapshot(dir), before);

  // run --out: the suite folder, a folder holding it, one holding the gate file it reads, the
  // --reuse folder.
  const fs::path suite = dir / "suite";
  write(suite / "alpha.json", shadeproof::harness::testing::tiny_scene("alpha", "flat", false));
  write(suite / "gate.json", kEmptyGate);
  const fs::path gateless = dir / "gateless";  // its gate file is elsewhere (--gate)
  write(gateless / "alpha.json", shadeproof::harness::testing::tiny_scene("alpha", "flat", false));
  write(dir / "outside" / "gate.json", kEmptyGate);
  before = snapshot(dir);
  for (const std::string& extra :
       {"--suite " + q(suite) + " --out " + q(suite), "--suite " + q(suite) + " --out " + q(suite / "."),
        "--suite " + q(suite) + " --out " + q(dir),
        "--suite " + q(gateless) + " --out " + q(dir / "outside") + " --gate " +
            q(dir / "outside" / "gate.json"),
        "--suite " + q(suite) + " --out " + q(dir / "outside") + " --reuse " +
            q(dir / "outside" / ".")}) {
    const CliRun run = run_shadeproof("run", "-q --no-plot --backends truth " + extra);
    expect_refused(run, "--out", "");
    EXPECT_EQ(snapshot(dir), before) << extra;
  }

  // report --merge --out inside a shard.
  const fs::path shard = write_shard("shard", [](json&) {});
  before = snapshot(dir);
  expect_refused(
      run_shadeproof("report", "-q --no-plot --merge " + q(shard) + " --out " + q(shard / "m")),
      "--out", "shard directory");
  EXPECT_EQ(snapshot(dir), before);
}

// OBJ paths: `run` confines them to the suite folder unless --allow-outside-paths; `render`
// with --confine DIR to DIR.
TEST_F(CliPaths, ObjPathsAreConfinedWhenAsked) {
  const fs::path suite = dir / "suite";
  write_triangle(dir / "outside.obj");
  write_obj_scene(suite / "alpha.json", "../outside.obj");
  write(suite / "gate.json", kEmptyGate);
  const auto before = snapshot(dir);
  const std::string run_args = "-q --no-plot --backends truth --suite " + q(suite) + " --out " +
                               q(dir / "out");
  expect_refused(run_shadeproof("run", run_args), (suite / "alpha.json").string(),
                 "/objects/0/shape/path");
  expect_refused(run_shadeproof("render", q(suite / "alpha.json") + " --confine " + q(suite) +
                                              " -o " + q(dir / "x.exr")),
                 (suite / "alpha.json").string(), "/objects/0/shape/path");
  EXPECT_EQ(snapshot(dir), before);
  write_obj_scene(suite / "alpha.json", (dir / "outside.obj").string());  // absolute
  expect_refused(run_shadeproof("run", run_args), "alpha.json", "/objects/0/shape/path");

  // Let out explicitly: rendered.
  const CliRun allowed = run_shadeproof("run", run_args + " --allow-outside-paths");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}

}  // namespace
