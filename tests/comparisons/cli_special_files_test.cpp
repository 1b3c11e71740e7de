// Special files and unusable names: a FIFO or a device as an input is refused at once (a
// FIFO would block forever, /dev/zero exhaust memory); a character device as an output is
// written, not replaced; a suite entry that cannot be read fails the run before rendering;
// an output name that cannot be created is refused before any work.
#include "cli_test_support.hpp"
#include "harness/harness_test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof::test;  // run_shadeproof, expect_refused, snapshot, kEmptyGate
const auto q = quote;
using nlohmann::json;

struct CliSpecialFiles : ::testing::Test {
  fs::path dir, suite, scene;
  void SetUp() override {
    dir = fresh_test_dir("shadeproof_special_");
    suite = dir / "suite";
    fs::create_directories(suite);
    scene = suite / "alpha.json";
    write(scene, shadeproof::harness::testing::tiny_scene("alpha", "flat", false));
    write(suite / "gate.json", kEmptyGate);
  }
  static void write(const fs::path& path, const std::string& text) {
    shadeproof::harness::write_text_file(path.string(), text);
  }
  fs::path fifo(const std::string& name) {
    const fs::path path = dir / name;
    EXPECT_EQ(mkfifo(path.c_str(), 0600), 0);
    return path;
  }
};

// Scene, OBJ, compare input, gate file, summary.json: a FIFO or a device is no input.
TEST_F(CliSpecialFiles, NonRegularInputsAreRefusedWithoutBlocking) {
  const fs::path fifo_json = fifo("fifo.json");
  const std::string out = q(dir / "x.exr");
  expect_refused(run_shadeproof("render", q(fifo_json) + " -o " + out), fifo_json.string(),
                 "is a FIFO");
  json s = json::parse(shadeproof::harness::testing::tiny_scene("o", "flat", false));
  for (const std::string& obj : {fifo("fifo.obj").string(), std::string("/dev/zero")}) {
    s["objects"][0]["shape"] = {{"type", "obj"}, {"path", obj}};
    write(dir / "obj.json", s.dump());
    expect_refused(run_shadeproof("render", q(dir / "obj.json") + " -o " + out),
                   "/objects/0/shape/path", obj);
  }
  expect_refused(run_shadeproof("compare", q(fifo_json) + " " + q(fifo_json)), fifo_json.string(),
                 "is a FIFO");
  expect_refused(run_shadeproof("run", "-q --no-plot --backends truth --suite " + q(suite) +
                                           " --gate " + q(fifo_json) + " --out " + q(dir / "out")),
                 fifo_json.string(), "is a FIFO");
  fs::create_directories(dir / "shard");
  mkfifo((dir / "shard" / "summary.json").c_str(), 0600);
  expect_refused(run_shadeproof("report", "-q --no-plot --merge " + q(dir / "shard") + " --out " +
                                              q(dir / "merged")),
                 "summary.json", "is a FIFO");
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "merged"));
}

// A character device is written into, never renamed over; a FIFO as the output of a run's
// `cmd:` renderer is no image (the read would block forever).
TEST_F(CliSpecialFiles, DevicesAreWrittenIntoAndNeverReadAsImages) {
  const std::string image = (dir / "a.exr").string();
  ASSERT_EQ(run_shadeproof("render", "-q " + q(scene) + " -o " + q(image)).exit_code, 0);
  const CliRun run = run_shadeproof("compare", q(image) + " " + q(image) + " --json /dev/null");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));

  const std::string fifo_renderer =
      "--backend 'fifo=cmd:/bin/sh -c \"mkfifo \\\"$1\\\"\" sh {out} {scene}'";
  const CliRun fifo_run = run_shadeproof(
      "run", "-q --no-plot --backends truth " + fifo_renderer + " --suite " + q(suite) +
                 " --out " + q(dir / "out"));
  EXPECT_EQ(fifo_run.exit_code, 1) << fifo_run.output;  // the failed render fails the run
  const std::string md = shadeproof::harness::read_text_file((dir / "out" / "report.md").string());
  EXPECT_NE(md.find("is a FIFO"), std::string::npos) << md;
}

// A dangling link or a directory named like a scene: the run fails before rendering (exit 2,
// the entry named), never a pass with fewer scenes.
TEST_F(CliSpecialFiles, UnreadableSuiteEntriesFailTheRun) {
  const std::string args = "-q --no-plot --backends truth --suite " + q(suite) + " --out " +
                           q(dir / "out");
  fs::create_symlink(suite / "gone.json", suite / ".#alpha.json");  // hidden: not a scene
  fs::create_symlink(suite / "gone.json", suite / "dangling.json");
  auto before = snapshot(dir);
  expect_refused(run_shadeproof("run", args), (suite / "dangling.json").string(),
                 "symbolic link to a file that does not exist");
  EXPECT_EQ(snapshot(dir), before);
  fs::remove(suite / "dangling.json");
  fs::create_directories(suite / "folder.json");
  before = snapshot(dir);
  expect_refused(run_shadeproof("run", args), (suite / "folder.json").string(), "Is a directory");
  EXPECT_EQ(snapshot(dir), before);
}

// Output names that cannot be created are refused with the other output checks, before the
// scene is rendered: a name too long for its temporary file, an empty path (a file or a
// folder, given as '' is refused, never taken for "not given").
TEST_F(CliSpecialFiles, UnusableOutputNamesAreRefusedUpFront) {
  const auto before = snapshot(dir);
  const std::string long_name = (dir / (std::string(250, 'n') + ".exr")).string();
  expect_refused(run_shadeproof("render", q(scene) + " -o " + q(long_name)), "-o",
                 "file name too long");
  expect_refused(run_shadeproof("compare", q(scene) + " " + q(scene) + " --json ''"), "--json",
                 "empty path");
  expect_refused(run_shadeproof("render", q(scene) + " -o ''"), "-o", "empty path");
  expect_refused(run_shadeproof("formulas", "--samples 1 --json ''"), "--json", "empty path");
  expect_refused(run_shadeproof("formulas", "--samples 1 --out ''"), "--out", "empty path");
  expect_refused(run_shadeproof("run", "--suite " + q(suite) + " --out ''"), "--out", "empty path");
  expect_refused(run_shadeproof("report", "--merge " + q(suite) + " --out ''"), "--out",
                 "empty path");
  EXPECT_EQ(snapshot(dir), before);
}

}  // namespace
