// Replays the fuzz corpora through the fuzz targets in every build (fuzz_targets.hpp): each
// input in tests/fuzz/regressions/<target>/ (inputs that once crashed a target, kept after
// the fix), the text seeds of the standard suite and the binary seeds fuzz_seeds wrote (the
// CTest fixture fuzz_seeds) must be accepted or refused with an error naming the file.
// Inputs under regressions/pending/ reproduce defects not fixed yet and are not replayed.
// Also: the readers' in-memory entry points read what their path versions read.
#include "fuzz_targets.hpp"

#include "obj_load.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace shadeproof::fuzz {
namespace {

namespace fs = std::filesystem;

// The directories replayed through one target: its regressions and its seed corpora.
std::vector<fs::path> corpus_dirs(std::string_view target) {
  const fs::path here = SHADEPROOF_FUZZ_SOURCE_DIR, root = SHADEPROOF_FUZZ_PROJECT_DIR;
  std::vector<fs::path> dirs = {here / "regressions" / target, fs::path(SHADEPROOF_FUZZ_SEED_DIR) / target};
  if (target == "scene_json")
    dirs.insert(dirs.end(), {root / "comparisons/scenes", root / "tests/model/data/good",
                             root / "tests/model/data/bad"});
  if (target == "obj") dirs.insert(dirs.end(), {root / "comparisons/scenes/meshes", root / "tests/model/data/obj"});
  if (target == "gate") dirs.push_back(root / "comparisons/scenes/gate.json");
  return dirs;
}

std::vector<fs::path> inputs(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_regular_file(dir)) return {dir};
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != "README.md") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string target_name(const ::testing::TestParamInfo<NamedTarget>& param) {
  return std::string(param.param.name);
}

class Replay : public ::testing::TestWithParam<NamedTarget> {};

TEST_P(Replay, EveryCorpusInputIsAcceptedOrRefusedNamingTheFile) {
  std::size_t replayed = 0;
  for (const fs::path& dir : corpus_dirs(GetParam().name)) {
    for (const fs::path& input : inputs(dir)) {
      const std::string bytes = read_bytes(input);
      SCOPED_TRACE(input.string());
      EXPECT_NO_THROW(GetParam().run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      ++replayed;
    }
  }
  // Every target has seeds: a corpus that went missing (a moved folder, fuzz_seeds not run
  // first) must not pass by replaying nothing.
  EXPECT_GT(replayed, 0u);
}

INSTANTIATE_TEST_SUITE_P(Targets, Replay, ::testing::ValuesIn(kTargets), target_name);

std::string image_bytes(const model::Image& image) {
  std::string bytes;
  auto append = [&](const auto& channel) {
    bytes.append(reinterpret_cast<const char*>(channel.data()), channel.size() * sizeof(channel[0]));
  };
  append(image.r), append(image.g), append(image.b), append(image.coverage), append(image.depth),
      append(image.id);
  return bytes;
}

std::vector<fs::path> seeds(std::string_view target) {
  return inputs(fs::path(SHADEPROOF_FUZZ_SEED_DIR) / target);
}

TEST(BytesEntryPoints, ReadWhatThePathVersionsRead) {
  for (const fs::path& path : seeds("exr")) {
    const model::Image want = model::read_exr(path.string());
    const model::Image got = model::read_exr_bytes(read_bytes(path), "x.exr");
    EXPECT_EQ(got.width, want.width) << path;
    EXPECT_EQ(image_bytes(got), image_bytes(want)) << path;
    EXPECT_EQ(got.metadata, want.metadata) << path;
  }
  for (const fs::path& path : seeds("png")) {
    const auto want = model::read_png(path.string(), model::PngEncoding::kSrgb);
    const auto got = model::read_png_bytes(read_bytes(path), "x.png", model::PngEncoding::kSrgb);
    EXPECT_EQ(got.width, want.width) << path;
    EXPECT_EQ(image_bytes(got), image_bytes(want)) << path;
  }
  const fs::path meshes = fs::path(SHADEPROOF_FUZZ_PROJECT_DIR) / "comparisons/scenes/meshes";
  EXPECT_FALSE(inputs(meshes).empty()) << meshes << ": the standard meshes are compared";
  for (const fs::path& path : inputs(meshes)) {
    if (path.extension() != ".obj") continue;
    const auto want = model::detail::load_obj(path.string());
    const auto got = model::detail::parse_obj(read_bytes(path), "x.obj");
    EXPECT_EQ(got.mesh.positions, want.mesh.positions) << path;
    EXPECT_EQ(got.mesh.triangles, want.mesh.triangles) << path;
  }
  EXPECT_FALSE(seeds("exr").empty());
  EXPECT_FALSE(seeds("png").empty());
}

// A truncated file is refused naming the name given, like a short file on disk.
TEST(BytesEntryPoints, TruncatedBytesAreRefusedNamingTheFile) {
  for (const auto& [target, name] : {std::pair{"exr", "cut.exr"}, std::pair{"png", "cut.png"}}) {
    for (const fs::path& path : seeds(target)) {
      const std::string bytes = read_bytes(path);
      for (const std::size_t size : {std::size_t{0}, std::size_t{7}, bytes.size() / 2}) {
        const std::string cut = bytes.substr(0, size);
        try {
          if (std::string_view(target) == "exr")
            model::read_exr_bytes(cut, name);
          else
            model::read_png_bytes(cut, name, model::PngEncoding::kLinear);
          ADD_FAILURE() << path << " cut to " << size << " bytes was read";
        } catch (const model::IoError& e) {
          EXPECT_TRUE(std::string_view(e.what()).starts_with(std::string(name) + ": ")) << e.what();
        }
      }
    }
  }
}

}  // namespace
}  // namespace shadeproof::fuzz
