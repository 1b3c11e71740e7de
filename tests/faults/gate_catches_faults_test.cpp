// The gate proves it catches faults: the standard suite's gate (comparisons/scenes/gate.json)
// on the fast path passes the clean build and fails each fault of fast/src/faults.hpp.
//
// The truth (the reference at 113 bits) and the floor (reference-f32in) are rendered once,
// by the clean `shadeproof run` with --keep-images; every faulty run reuses them
// (RunOptions::reuse_dir) and renders only the fast path. The faulty runs are the
// fault-injection harness (the library `shadeproof-faulty` is built on) in a child process
// each: the fault is selected once per process, from SHADEPROOF_FAULT.
#include "faults.hpp"
#if SHADEPROOF_HAVE_MESA_FAULTS
#include "shadeproof/mesa/faults.hpp"
#endif
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/harness/summary_json.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace shadeproof {
namespace {

namespace fs = std::filesystem;
using fast::faults::kFaultNames;

fs::path temp_dir() {
  std::string pattern = (fs::temp_directory_path() / "shadeproof-faults-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) std::abort();
  return pattern;
}

int exit_code_of(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128; }

// The standard suite's gate on `backend` with `fault` selected through `variable`, in a child
// process, the reference renders taken from `reuse`. Returns the run's exit code.
int run_faulty(const std::string& fault, const fs::path& out, const fs::path& reuse,
               const char* variable, const char* backend) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    setenv(variable, fault.c_str(), 1);
    int code = 70;
    try {
      harness::RunOptions o;
      o.suite_dir = SHADEPROOF_SCENE_DIR;
      o.out_dir = out.string();
      o.backends = {backend, "reference-f32in"};
      o.reuse_dir = reuse.string();
      o.plot = false;
      o.progress = false;
      o.threads = 2;
      code = harness::run_suite(o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", fault.c_str(), e.what());
      code = 2;
    }
    std::fflush(nullptr);
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return exit_code_of(status);
}

struct Caught {
  std::vector<std::string> scenes;  // the scenes whose gate failed
  std::vector<std::string> problems;  // renders that failed or were not reused
};

Caught read_run(const fs::path& out) {
  Caught c;
  const harness::Summary s = harness::read_summary((out / "summary.json").string());
  for (const auto& scene : s.scenes) {
    if (scene.verdict == harness::Verdict::fail) c.scenes.push_back(scene.name);
    for (const auto& r : scene.renders) {
      const bool reference = r.configuration == "truth" || r.configuration == "reference-f32in";
      // A render refused for a NaN or -inf colour (docs/robustness.md) is the fault
      // caught by the render itself: its pairs fail like any failed render's. Any other
      // failure is a problem of the run, not a catch.
      const bool undefined = r.reason.find("NaN or -inf colour") != std::string::npos;
      if (r.status == harness::RenderStatus::failed && !undefined) {
        c.problems.push_back(scene.name + "/" + r.configuration + " failed: " + r.reason);
      } else if (reference && r.reason.rfind("reused from ", 0) != 0) {
        c.problems.push_back(scene.name + "/" + r.configuration + " not reused: " + r.reason);
      }
    }
  }
  return c;
}

// One backend's faults: the clean `shadeproof` passes the standard gate on `backend` (its
// reference renders kept for the faulty runs), the faulty build with fault "none" passes too,
// and every other fault of `names`, selected through `variable`, fails it. Prints the table
// README.md shows.
template <std::size_t N>
void expect_every_fault_caught(const std::array<std::string_view, N>& names,
                               const char* variable, const char* backend,
                               const std::string& extra_options) {
  const fs::path dir = temp_dir();
  const fs::path clean = dir / "clean";
  const std::string command = std::string(SHADEPROOF_CLI) + " run --suite " +
                              SHADEPROOF_SCENE_DIR + " --out " + clean.string() +
                              " --backends " + backend + ",reference-f32in --threads 2 "
                              "--keep-images --no-plot --quiet" + extra_options;
  ASSERT_EQ(exit_code_of(std::system(command.c_str())), 0)
      << "the clean build fails the gate: " << (clean / "report.md").string();

  int caught = 0;
  std::string table = std::string("| ") + backend +
                      " fault | caught | scenes whose gate fails |\n|---|---|---|\n";
  for (std::string_view name : names) {
    const std::string fault(name);
    const int code = run_faulty(fault, dir / fault, clean, variable, backend);
    ASSERT_TRUE(fs::exists(dir / fault / "summary.json")) << fault << ": exit " << code;
    const Caught c = read_run(dir / fault);
    EXPECT_TRUE(c.problems.empty()) << fault << ": " << c.problems.front();
    std::string scenes;
    for (const auto& s : c.scenes) scenes += (scenes.empty() ? "" : ", ") + s;
    if (fault == "none") {
      EXPECT_EQ(code, 0) << "the fault-injection build with no fault fails on: " << scenes;
      continue;
    }
    EXPECT_EQ(code, 1) << fault << " is not caught by the gate";
    caught += code == 1;
    table += "| " + fault + " | " + (code == 1 ? "yes" : "**no**") + " | " + scenes + " |\n";
    ::testing::Test::RecordProperty(fault, scenes);
  }
  std::printf("%s\ncatch rate %d/%zu (runs in %s)\n", table.c_str(), caught, N - 1,
              dir.c_str());
  EXPECT_EQ(caught, static_cast<int>(N) - 1);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(GateCatchesFaults, CleanPassesAndEveryFaultFails) {
  ASSERT_EQ(kFaultNames.size(), 13u) << "none and the twelve faults";
  expect_every_fault_caught(kFaultNames, "SHADEPROOF_FAULT", "fast", "");
}

#if SHADEPROOF_HAVE_MESA_FAULTS
// The same for Mesa (llvmpipe): the shaders' and the set-up's faults of
// shadeproof/mesa/faults.hpp, selected by SHADEPROOF_MESA_FAULT.
TEST(GateCatchesFaults, MesaCleanPassesAndEveryFaultFails) {
  expect_every_fault_caught(mesa::faults::kFaultNames, "SHADEPROOF_MESA_FAULT", "mesa-llvmpipe",
                            " --require mesa");
}
#endif

// An unknown fault name stops `shadeproof-faulty` before anything is rendered, with the
// valid names.
TEST(GateCatchesFaults, UnknownFaultIsRefusedWithTheValidNames) {
  const fs::path dir = temp_dir();
  const std::string log = (dir / "stderr.txt").string();
  const std::string command = std::string("SHADEPROOF_FAULT=reflect-sing ") +
                              SHADEPROOF_FAULTY_CLI + " render " + SHADEPROOF_SCENE_DIR +
                              "/flat_cube.json --backend fast -o " + (dir / "x.exr").string() +
                              " 2> " + log;
  const int code = exit_code_of(std::system(command.c_str()));
  std::string text;
  if (FILE* f = std::fopen(log.c_str(), "r")) {
    char buffer[4096];
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
    text.assign(buffer, n);
    std::fclose(f);
  }
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("reflect-sing"), std::string::npos) << text;
  for (std::string_view name : kFaultNames) {
    EXPECT_NE(text.find(std::string(name)), std::string::npos) << name << " not listed: " << text;
  }
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shadeproof
