// Every subcommand that reads JSON refuses the same defects with exit 2, naming the file and
// the position, and never printing what it read: a scene (render), a gate file (run --gate),
// a shard's summary.json (report --merge).
#include "cli_test_support.hpp"
#if __has_include("shadeproof/harness/gate.hpp")
#include "harness/harness_test_util.hpp"
#endif

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;
using shadeproof::test::CliRun;
using shadeproof::test::run_shadeproof;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("shadeproof_cli_json_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct Defect {
  const char* name;
  std::string text;
  std::string where;
};

// "PRIVATE" stands for a key file given by mistake: its content must never be printed.
const Defect kDefects[] = {
    {"not_json", "-----BEGIN PRIVATE KEY-----\nMIIE\n", "line 1, column 2"},
    {"duplicate_key", R"({"version": 1, "version": 1, "PRIVATE": 0})", "/version"},
    {"nul_byte", "{}\0PRIVATE"s, "line 1, column 3"},
    {"trailing", "{}\nPRIVATE", "line 2, column 1"},
    {"overflow", R"({"PRIVATE": 1e999})", "line 1, column 13"},
};

void expect_refused(const CliRun& run, const std::string& file, const Defect& d) {
  SCOPED_TRACE(d.name);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(file + ": " + d.where + ": "), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("PRIVATE"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("MIIE"), std::string::npos) << run.output;
}

TEST(CliJsonInput, RenderRefusesTheSceneFile) {
  const fs::path dir = fresh_dir("render");
  for (const Defect& d : kDefects) {
    const fs::path scene = dir / (std::string(d.name) + ".json");
    write(scene, d.text);
    const CliRun run = run_shadeproof("render", scene.string() + " -o " + (dir / "x.exr").string());
    expect_refused(run, scene.string(), d);
    EXPECT_FALSE(fs::exists(dir / "x.exr"));
  }
}

#if __has_include("shadeproof/harness/gate.hpp")
TEST(CliJsonInput, RunRefusesTheGateFile) {
  const fs::path dir = fresh_dir("run");
  const fs::path suite = shadeproof::harness::testing::write_tiny_suite(
      dir / "suite", R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": []}})");
  for (const Defect& d : kDefects) {
    const fs::path gate = dir / (std::string(d.name) + ".json");
    write(gate, d.text);
    const CliRun run = run_shadeproof(
        "run", "-q --suite " + suite.string() + " --gate " + gate.string() + " --out " +
                   (dir / "out").string());
    expect_refused(run, gate.string(), d);
  }
}

TEST(CliJsonInput, ReportRefusesASummary) {
  const fs::path dir = fresh_dir("report");
  for (const Defect& d : kDefects) {
    const fs::path shard = dir / d.name;
    fs::create_directories(shard);
    write(shard / "summary.json", d.text);
    const CliRun run = run_shadeproof(
        "report", "-q --merge " + shard.string() + " --out " + (dir / "merged").string());
    expect_refused(run, (shard / "summary.json").string(), d);
  }
}
#endif

}  // namespace
