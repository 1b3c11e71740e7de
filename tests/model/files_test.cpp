// files.hpp: only regular inputs are read, within their bounds; names that become file names
// pass one check; outputs refuse what cannot be written and write devices directly.
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace shadeproof::model {
namespace {

namespace fs = std::filesystem;

struct Files : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    dir = fs::path(::testing::TempDir()) /
          ("shadeproof_files_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  std::string refusal(const std::string& path, std::uint64_t max = kMaxJsonInputBytes) {
    try {
      read_input_file(path, max, "scene file");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e.problem();
    }
    return "";
  }
};

TEST_F(Files, NamesThatCannotBeFileNamesAreRefused) {
  for (const char* bad : {"", "../../x", "a/b", "a\\b", "..", ".hidden", "tab\there", "nl\nx"})
    EXPECT_NE(file_name_problem(bad), "") << bad;
  EXPECT_NE(file_name_problem(std::string("nul\0x", 5)), "");
  EXPECT_NE(file_name_problem(std::string(kMaxNameBytes + 1, 'a')), "");
  for (const char* good : {"phong_sphere", "a..b", "cmd-x", "ÿ-utf8·name"})
    EXPECT_EQ(file_name_problem(good), "") << good;
  EXPECT_EQ(file_name_problem(std::string(kMaxNameBytes, 'a')), "");
}

// FIFOs, devices, directories and dangling links are refused without being opened for long:
// a FIFO with no writer would block a plain open forever, /dev/zero would never end.
TEST_F(Files, OnlyRegularFilesAreRead) {
  const fs::path fifo = dir / "fifo.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refusal(fifo.string()).find("is a FIFO"), std::string::npos);
  EXPECT_NE(refusal("/dev/zero").find("is a character device"), std::string::npos);
  EXPECT_NE(refusal(dir.string()).find("Is a directory"), std::string::npos);
  fs::create_symlink(dir / "gone.json", dir / "dangling.json");
  EXPECT_NE(refusal((dir / "dangling.json").string()).find("symbolic link"), std::string::npos);
  EXPECT_NE(input_file_problem(fifo.string()), "");
  EXPECT_THROW(std::fclose(open_input_file(fifo.string())), IoError);
  EXPECT_THROW(load_scene(fifo.string()), InputError);
}

// A file larger than its kind's bound is refused by its size, before it is read (a sparse
// file: no disk space used).
TEST_F(Files, InputsAreBoundedBySize) {
  const fs::path big = dir / "big.json";
  { std::ofstream(big) << "{}"; }
  fs::resize_file(big, kMaxJsonInputBytes + 1);
  EXPECT_NE(refusal(big.string()).find("more than"), std::string::npos);
  EXPECT_EQ(refusal(big.string(), kMaxJsonInputBytes + 1), "");
}

TEST_F(Files, WithinComparesByIdentity) {
  fs::create_directories(dir / "suite" / "meshes");
  fs::create_symlink(dir, dir / "suite" / "escape");
  const std::string suite = (dir / "suite").string();
  EXPECT_TRUE(is_within((dir / "suite" / "meshes" / "m.obj").string(), suite));
  EXPECT_TRUE(is_within(suite + "/./meshes/../meshes/new.obj", suite));
  EXPECT_TRUE(is_within(suite, suite));
  EXPECT_FALSE(is_within((dir / "suite" / ".." / "m.obj").string(), suite));
  EXPECT_FALSE(is_within((dir / "suite" / "escape" / "m.obj").string(), suite));  // a link out
  EXPECT_FALSE(is_within("/etc/passwd", suite));
}

TEST_F(Files, OutputsThatCannotBeWrittenAreRefusedUpFront) {
  EXPECT_EQ(output_file_problem(""), "empty path");
  EXPECT_NE(output_file_problem(dir.string()).find("directory"), std::string::npos);
  EXPECT_NE(output_file_problem((dir / "no" / "x.exr").string()).find("does not exist"),
            std::string::npos);
  const std::string long_name = (dir / (std::string(246, 'n') + ".exr")).string();
  EXPECT_NE(output_file_problem(long_name).find("too long"), std::string::npos);
  EXPECT_EQ(output_file_problem((dir / "fine.exr").string()), "");
  EXPECT_TRUE(fs::is_empty(dir));  // the probes leave nothing behind
}

// A character device is written directly: renaming a temporary file over /dev/null would
// replace the device by a regular file (for root).
TEST_F(Files, CharacterDevicesAreWrittenDirectly) {
  EXPECT_EQ(output_file_problem("/dev/null"), "");
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(output_file_problem(fifo.string()), "is a FIFO that no process reads");
  fs::remove(fifo);
  write_output_file("/dev/null", "discarded\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  write_output_file((dir / "out.txt").string(), "kept\n");
  EXPECT_EQ(fs::file_size(dir / "out.txt"), 5u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// Through a symbolic link the file it names is replaced and the link stays (as /dev/stdout
// redirected to a file): the temporary file and the probe are beside that file.
TEST_F(Files, ThroughALinkTheFileItNamesIsReplaced) {
  fs::create_directories(dir / "real");
  { std::ofstream(dir / "real" / "out.txt") << "old"; }
  fs::create_symlink(dir / "real" / "out.txt", dir / "link.txt");
  EXPECT_EQ(output_file_problem((dir / "link.txt").string()), "");
  write_output_file((dir / "link.txt").string(), "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  std::ifstream in(dir / "real" / "out.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "new");
}

}  // namespace
}  // namespace shadeproof::model
