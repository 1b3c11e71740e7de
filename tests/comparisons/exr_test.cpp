// OpenEXR I/O of model::Image: bit-exact round trip, foreign layouts, refusals.
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/image.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <half.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using shadeproof::model::Image;
using shadeproof::model::IoError;
using shadeproof::model::read_exr;
using shadeproof::model::write_exr;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("shadeproof_exr_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Writes a file with the given channels, each filled by value(channel index, pixel index).
template <typename Value>
void write_foreign(const std::string& path, int w, int h,
                   const std::vector<std::pair<std::string, Imf::PixelType>>& layout,
                   Value value, Imath::V2i origin = {0, 0}) {
  Imath::Box2i window(origin, origin + Imath::V2i(w - 1, h - 1));
  Imf::Header header(window, window);
  std::vector<std::vector<std::uint32_t>> storage;  // 4 bytes per sample: fits every type
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < layout.size(); ++c) {
    header.channels().insert(layout[c].first, Imf::Channel(layout[c].second));
    storage.emplace_back(static_cast<std::size_t>(w * h));
  }
  for (std::size_t c = 0; c < layout.size(); ++c) {
    auto& plane = storage[c];
    for (int i = 0; i < w * h; ++i) {
      const float v = value(static_cast<int>(c), i);
      switch (layout[c].second) {
        case Imf::HALF: {
          const half hv(v);
          std::uint16_t bits = hv.bits();
          std::memcpy(&plane[static_cast<std::size_t>(i)], &bits, sizeof bits);
          break;
        }
        case Imf::FLOAT: std::memcpy(&plane[static_cast<std::size_t>(i)], &v, sizeof v); break;
        default: plane[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(v); break;
      }
    }
    // Half samples are packed at 4-byte stride: the low 2 bytes of each slot.
    frame.insert(layout[c].first,
                 Imf::Slice::Make(layout[c].second, plane.data(), window, 4, 4 * std::size_t(w)));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(h);
}

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(Exr, RoundTripKeepsEveryChannelBitForBitAndTheMetadata) {
  const fs::path dir = fresh_dir("roundtrip");
  Image image(5, 3);
  const float specials[] = {0.0f, -0.0f, 1.0f, 65504.0f, 1e30f, 1.17549435e-38f,
                            1.4e-45f, -3.5f, std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(), 0.1f, 7.0e-8f};
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    image.r[i] = specials[i % 12];
    image.g[i] = specials[(i + 3) % 12];
    image.b[i] = static_cast<float>(i) / 7.0f;
    image.coverage[i] = (i % 2 == 0) ? 1.0f : 0.0f;
    image.id[i] = i == 4 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(i * 1000003u);
    image.depth[i] = i % 3 == 0 ? std::numeric_limits<float>::infinity() : 1.0f / static_cast<float>(i);
  }
  image.metadata["shadeproof:backend"] = "reference";
  image.metadata["shadeproof:precision"] = "113";
  image.metadata["empty value"] = "";

  const std::string path = (dir / "a.exr").string();
  write_exr(path, image);
  const Image back = read_exr(path);
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    EXPECT_EQ(bits(back.r[i]), bits(image.r[i])) << i;
    EXPECT_EQ(bits(back.g[i]), bits(image.g[i])) << i;
    EXPECT_EQ(bits(back.b[i]), bits(image.b[i])) << i;
    EXPECT_EQ(bits(back.coverage[i]), bits(image.coverage[i])) << i;
    EXPECT_EQ(bits(back.depth[i]), bits(image.depth[i])) << i;
    EXPECT_EQ(back.id[i], image.id[i]) << i;
  }
  EXPECT_EQ(back.metadata.at("shadeproof:backend"), "reference");
  EXPECT_EQ(back.metadata.at("shadeproof:precision"), "113");
  EXPECT_EQ(back.metadata.at("empty value"), "");
  // Nothing but the file itself is left in the directory.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Exr, HalfRgbWithoutOurChannelsReadsExactlyWithDefaults) {
  const fs::path dir = fresh_dir("half");
  const std::string path = (dir / "half.exr").string();
  // Values exactly representable as half: k/8 − 2.
  write_foreign(path, 4, 2, {{"R", Imf::HALF}, {"G", Imf::HALF}, {"B", Imf::HALF}},
                [](int c, int i) { return static_cast<float>(c * 8 + i) / 8.0f - 2.0f; });
  const Image image = read_exr(path);
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 2);
  for (int i = 0; i < 8; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(image.r[k], static_cast<float>(i) / 8.0f - 2.0f);
    EXPECT_EQ(image.g[k], static_cast<float>(8 + i) / 8.0f - 2.0f);
    EXPECT_EQ(image.b[k], static_cast<float>(16 + i) / 8.0f - 2.0f);
    EXPECT_EQ(image.coverage[k], 1.0f);  // no A: every pixel covered
    EXPECT_EQ(image.id[k], 0u);
    EXPECT_TRUE(std::isinf(image.depth[k]) && image.depth[k] > 0);
  }
}

TEST(Exr, HalfRoundsFloatValuesToHalfPrecision) {
  const fs::path dir = fresh_dir("halfround");
  const std::string path = (dir / "h.exr").string();
  write_foreign(path, 1, 1, {{"R", Imf::HALF}, {"G", Imf::HALF}, {"B", Imf::HALF}},
                [](int, int) { return 0.1f; });
  const Image image = read_exr(path);
  // half(0.1) = 1638/16384 = 0.0999755859375 (nearest half to 0.1).
  EXPECT_EQ(image.r[0], 0.0999755859375f);
}

TEST(Exr, LuminanceAloneIsGreyAndOffsetWindowIsTheImage) {
  const fs::path dir = fresh_dir("grey");
  const std::string path = (dir / "y.exr").string();
  write_foreign(path, 3, 2, {{"Y", Imf::FLOAT}, {"A", Imf::HALF}, {"id", Imf::UINT}},
                [](int c, int i) { return c == 0 ? 0.25f * static_cast<float>(i) : c == 1 ? 0.5f : 7.0f; },
                Imath::V2i(-10, 20));
  const Image image = read_exr(path);
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 2);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(image.r[i], 0.25f * static_cast<float>(i));
    EXPECT_EQ(image.g[i], image.r[i]);
    EXPECT_EQ(image.b[i], image.r[i]);
    EXPECT_EQ(image.coverage[i], 0.5f);
    EXPECT_EQ(image.id[i], 7u);
  }
}

TEST(Exr, MissingColourChannelsAreRefusedNamingFileAndChannels) {
  const fs::path dir = fresh_dir("missing");
  const std::string path = (dir / "z.exr").string();
  write_foreign(path, 2, 2, {{"R", Imf::FLOAT}, {"Z", Imf::FLOAT}}, [](int, int) { return 1.0f; });
  try {
    (void)read_exr(path);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("no R, G, B"), std::string::npos) << message;
    EXPECT_NE(message.find("R, Z"), std::string::npos) << message;
  }
}

TEST(Exr, UnreadableFileIsAnIoErrorNamingIt) {
  const fs::path dir = fresh_dir("unreadable");
  const std::string missing = (dir / "nothing.exr").string();
  EXPECT_THROW((void)read_exr(missing), IoError);
  const std::string garbage = (dir / "garbage.exr").string();
  { std::FILE* f = std::fopen(garbage.c_str(), "wb"); std::fputs("not an exr", f); std::fclose(f); }
  try {
    (void)read_exr(garbage);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
  }
}

TEST(Exr, FailedWriteLeavesNoTemporaryFileBehind) {
  const fs::path dir = fresh_dir("failure");
  Image image(2, 2);
  // The destination is a non-empty directory: the temporary file is written, the rename fails.
  const fs::path target = dir / "occupied";
  fs::create_directories(target / "inside");
  try {
    write_exr(target.string(), image);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  // Only the occupied directory remains: no *.tmp-<pid>.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"occupied"});

  // A directory that does not exist: refused, nothing created.
  const fs::path nowhere = dir / "no" / "such" / "dir" / "x.exr";
  EXPECT_THROW(write_exr(nowhere.string(), image), IoError);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

TEST(Exr, ReservedOrInconsistentInputIsRefused) {
  const fs::path dir = fresh_dir("refused");
  Image image(2, 2);
  image.metadata["compression"] = "none";
  EXPECT_THROW(write_exr((dir / "a.exr").string(), image), IoError);
  Image broken(2, 2);
  broken.id.pop_back();
  EXPECT_THROW(write_exr((dir / "b.exr").string(), broken), IoError);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
