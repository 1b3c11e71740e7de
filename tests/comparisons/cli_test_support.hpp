// Running the `shadeproof` executable from a test: exit code and everything it printed.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace shadeproof::test {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `shadeproof SUBCOMMAND ARGUMENTS` through the shell (arguments are quoted by the caller).
inline CliRun run_shadeproof(const std::string& subcommand, const std::string& arguments) {
  CliRun run;
  const std::string command =
      std::string(SHADEPROOF_CLI) + " " + subcommand + " " + arguments + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// A fresh, empty folder for the running test: TempDir/<prefix><test name>.
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) /
      (prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A path as one shell word.
inline std::string quote(const std::filesystem::path& path) {
  std::string word = "'";  // appended, not "'" + …: GCC 12 warns of a false overlap there
  word += path.string();
  word += '\'';
  return word;
}

// A gate file with no pair: a suite that only has to load and render.
inline const char* const kEmptyGate =
    R"({"version": 1, "why": "t", "default": {"why": "t", "pairs": []}})";

// A refusal: exit 2 and a message with both `file` and `what` (the field or the problem).
inline void expect_refused(const CliRun& run, const std::string& file, const std::string& what) {
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(file), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(what), std::string::npos) << run.output;
}

// Every entry under `dir` (symbolic links not followed) with its kind and, for a regular file,
// its content: equal snapshots before and after a refused command mean nothing was written,
// changed or removed.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> entries;
  if (!fs::exists(fs::symlink_status(dir))) return entries;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const fs::file_status status = entry.symlink_status();
    std::string value = std::to_string(static_cast<int>(status.type())) + ":";
    if (fs::is_regular_file(status)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      value += text.str();
    } else if (fs::is_symlink(status)) {
      value += fs::read_symlink(entry.path()).string();
    }
    entries[fs::relative(entry.path(), dir).string()] = value;
  }
  return entries;
}

}  // namespace shadeproof::test
