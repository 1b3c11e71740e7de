// An interrupted `run` (SIGINT, SIGTERM) kills the renderer it started, with its process
// group, removes its temporary files and exits with 128 + the signal number.
#include "cli_test_support.hpp"
#include "harness/harness_test_util.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using shadeproof::test::kEmptyGate;

// Waits for `done` with a bound far above what it takes: a guard against a hang, not a timing.
template <typename Done>
bool eventually(Done done) {
  for (int i = 0; i < 6000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Whether `pid` still runs (a zombie left for an init that does not reap counts as gone).
bool running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

class CliInterrupt : public ::testing::TestWithParam<int> {};

TEST_P(CliInterrupt, KillsTheRendererAndLeavesNoTemporaryFiles) {
  const int signal_number = GetParam();
  const fs::path dir = shadeproof::harness::testing::make_temp_dir("interrupt");
  const fs::path suite = dir / "suite", tmp = dir / "tmp", pid_file = dir / "renderer.pid";
  fs::create_directories(suite);
  fs::create_directories(tmp);
  shadeproof::harness::write_text_file(
      (suite / "alpha.json").string(),
      shadeproof::harness::testing::tiny_scene("alpha", "flat", false));
  shadeproof::harness::write_text_file((suite / "gate.json").string(), kEmptyGate);
  // The renderer records its pid, then sleeps far longer than any test runs.
  const std::string backend = "slow=cmd:/bin/sh -c 'echo $$ > " + pid_file.string() +
                              "; exec sleep 600' {scene} {out}";

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("TMPDIR", tmp.c_str(), 1);
    signal(signal_number, SIG_DFL);  // not ignored, even when the tests run as a background job
    const std::string suite_arg = suite.string(), out_arg = (dir / "out").string();
    execl(SHADEPROOF_CLI, SHADEPROOF_CLI, "run", "-q", "--no-plot", "--backends", "truth",
          "--backend", backend.c_str(), "--suite", suite_arg.c_str(), "--out", out_arg.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  pid_t renderer = 0;
  ASSERT_TRUE(eventually([&] {
    std::ifstream in(pid_file);
    return static_cast<bool>(in >> renderer) && renderer > 0;
  })) << "the renderer never started";
  ASSERT_TRUE(running(renderer));

  ASSERT_EQ(kill(pid, signal_number), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number);
  EXPECT_TRUE(eventually([&] { return !running(renderer); })) << "renderer " << renderer;
  EXPECT_TRUE(fs::is_empty(tmp)) << "temporary files left in " << tmp;
  // Nothing half-written in the output folder either: no *.tmp-<pid>, no partial EXR.
  for (const auto& entry : fs::recursive_directory_iterator(dir / "out")) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
    EXPECT_NE(entry.path().filename(), "cmd-slow.exr") << entry.path();
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, CliInterrupt, ::testing::Values(SIGINT, SIGTERM));

}  // namespace
