// run_process and run_forked: exit codes, the time limit, and a forked child that registers
// and writes files of its own while the parent's interrupt registry was locked for the fork.
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/interrupt.hpp"
#include "shadeproof/model/process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace shadeproof::model {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("shadeproof-process-test-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Process, ForkedWorkReturnsItsExitCodeAndItsOutput) {
  const fs::path dir = fresh_dir("exit");
  ProcessOptions o;
  o.stdout_path = (dir / "out.txt").string();
  o.time_limit_seconds = 30;
  const ProcessResult r = run_forked(
      [] {
        std::printf("from the child\n");
        return 7;
      },
      o);
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 7);
  std::ifstream in(dir / "out.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "from the child");
  fs::remove_all(dir);
}

// The parent holds its registry's lock while it forks; a child that registers a temporary
// path (every output file does) must not wait for it.
TEST(Process, AForkedChildWritesOutputsWithoutWaitingForTheParentsRegistry) {
  const fs::path dir = fresh_dir("registry");
  const TemporaryPath parents((dir / "parents").string());
  ProcessOptions o;
  o.time_limit_seconds = 30;
  const std::string target = (dir / "written.txt").string();
  const ProcessResult r = run_forked(
      [&] {
        write_output_file(target, "written by the child\n");
        return 0;
      },
      o);
  EXPECT_FALSE(r.timed_out) << "the child waited for a lock it inherited";
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(fs::exists(target));
  fs::remove_all(dir);
}

TEST(Process, ForkedWorkIsKilledAtTheTimeLimitAndThrowingWorkExitsSeventy) {
  ProcessOptions o;
  o.time_limit_seconds = 0.5;
  const ProcessResult hang = run_forked(
      [] {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        return 0;
      },
      o);
  EXPECT_TRUE(hang.timed_out);
  o.time_limit_seconds = 30;
  const ProcessResult thrown = run_forked([]() -> int { throw std::runtime_error("x"); }, o);
  EXPECT_EQ(thrown.exit_code, 70);
}

}  // namespace
}  // namespace shadeproof::model
