// PNG I/O: decoding of every supported layout, sRGB, previews, heatmap colours, refusals.
// Test files are written by a minimal encoder here (zlib only), independent of libpng.
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof::model;

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

void chunk(std::vector<unsigned char>& out, const char* type,
           const std::vector<unsigned char>& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  std::vector<unsigned char> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put32(out, static_cast<std::uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
}

// colour_type: 0 grey, 4 grey+alpha, 2 RGB, 6 RGBA; samples row-major, big-endian if 16-bit.
void write_test_png(const std::string& path, int w, int h, int bit_depth, int colour_type,
                    const std::vector<unsigned>& samples) {
  const int channels = colour_type == 0 ? 1 : colour_type == 4 ? 2 : colour_type == 2 ? 3 : 4;
  std::vector<unsigned char> raw;
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);  // filter: none
    for (int k = 0; k < w * channels; ++k) {
      const unsigned v = samples[static_cast<std::size_t>(y * w * channels + k)];
      if (bit_depth == 16) raw.push_back(static_cast<unsigned char>(v >> 8));
      raw.push_back(static_cast<unsigned char>(v & 0xFF));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> packed(size);
  compress(packed.data(), &size, raw.data(), static_cast<uLong>(raw.size()));
  packed.resize(size);
  std::vector<unsigned char> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> header;
  put32(header, static_cast<std::uint32_t>(w));
  put32(header, static_cast<std::uint32_t>(h));
  header.insert(header.end(), {static_cast<unsigned char>(bit_depth),
                               static_cast<unsigned char>(colour_type), 0, 0, 0});
  chunk(file, "IHDR", header);
  chunk(file, "IDAT", packed);
  chunk(file, "IEND", {});
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(file.data()),
                                              static_cast<std::streamsize>(file.size()));
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("shadeproof_png_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Png, GreyEightBitLinearIsCodeOver255) {
  const std::string path = (fresh_dir("grey8") / "g.png").string();
  write_test_png(path, 3, 1, 8, 0, {0, 51, 255});
  const Image image = read_png(path, PngEncoding::kLinear);
  ASSERT_EQ(image.width, 3);
  EXPECT_EQ(image.r[0], 0.0f);
  EXPECT_EQ(image.r[1], 0.2f);  // 51/255 rounded once to float
  EXPECT_EQ(image.g[1], 0.2f);
  EXPECT_EQ(image.b[2], 1.0f);
  EXPECT_EQ(image.coverage[1], 1.0f);  // no alpha: covered
  EXPECT_EQ(image.id[1], 0u);
}

TEST(Png, GreyAlphaGivesCoverage) {
  const std::string path = (fresh_dir("ga8") / "ga.png").string();
  write_test_png(path, 2, 1, 8, 4, {10, 255, 20, 0});
  const Image image = read_png(path, PngEncoding::kSrgb);
  EXPECT_EQ(image.coverage[0], 1.0f);
  EXPECT_EQ(image.coverage[1], 0.0f);  // alpha is never sRGB-decoded
  EXPECT_EQ(image.r[0], static_cast<float>(10.0 / 255.0 / 12.92));  // linear segment
}

TEST(Png, SixteenBitRgbAndRgba) {
  const fs::path dir = fresh_dir("rgb16");
  write_test_png((dir / "rgb.png").string(), 1, 2, 16, 2, {0, 32768, 65535, 1, 2, 3});
  const Image rgb = read_png((dir / "rgb.png").string(), PngEncoding::kLinear);
  ASSERT_EQ(rgb.height, 2);
  EXPECT_EQ(rgb.g[0], static_cast<float>(32768.0 / 65535.0));
  EXPECT_EQ(rgb.b[0], 1.0f);
  EXPECT_EQ(rgb.r[1], static_cast<float>(1.0 / 65535.0));
  write_test_png((dir / "rgba.png").string(), 1, 1, 16, 6, {65535, 0, 0, 16384});
  const Image rgba = read_png((dir / "rgba.png").string(), PngEncoding::kLinear);
  EXPECT_EQ(rgba.r[0], 1.0f);
  EXPECT_EQ(rgba.coverage[0], static_cast<float>(16384.0 / 65535.0));
}

TEST(Png, SrgbDecodeOfKnownCodes) {
  // IEC 61966-2-1: code 0.5 is linear 0.214041140…; the curve's ends are fixed.
  EXPECT_NEAR(srgb_decode(0.5f), 0.21404114, 1e-7);
  EXPECT_EQ(srgb_decode(0.0f), 0.0f);
  EXPECT_EQ(srgb_decode(1.0f), 1.0f);
  EXPECT_NEAR(srgb_encode(0.21404114f), 0.5f, 1e-7);
  EXPECT_EQ(srgb_encode(2.0f), 1.0f);  // clamped
  EXPECT_EQ(srgb_encode(-1.0f), 0.0f);
  EXPECT_EQ(srgb_encode(std::nanf("")), 0.0f);
  // Every 8-bit code survives decode then encode.
  for (int v = 0; v < 256; ++v) {
    const float c = static_cast<float>(v) / 255.0f;
    EXPECT_EQ(std::lround(255.0 * static_cast<double>(srgb_encode(srgb_decode(c)))), v) << v;
  }
}

TEST(Png, PreviewIsClampedAndSrgbEncoded) {
  const std::string path = (fresh_dir("preview") / "p.png").string();
  Image image(4, 1);
  image.r = {1.0f, 2.0f, -1.0f, 0.001f};  // 0.001 → 12.92·0.001·255 = 3.29 → code 3
  image.g = {0.0f, 0.0f, 0.0f, 0.0f};
  image.b = {0.21404114f, 0.0f, 0.0f, 0.0f};  // → code 0.5 → 127.5 ± → 127 or 128
  write_preview_png(path, image);
  const Image back = read_png(path, PngEncoding::kLinear);  // the raw codes
  EXPECT_EQ(back.r[0], 1.0f);
  EXPECT_EQ(back.r[1], 1.0f);
  EXPECT_EQ(back.r[2], 0.0f);
  EXPECT_EQ(back.r[3], static_cast<float>(3.0 / 255.0));
  EXPECT_NEAR(back.b[0] * 255.0f, 127.5f, 0.51f);
}

TEST(Png, HeatColoursRiseThroughRedAndYellow) {
  using C = std::array<std::uint8_t, 3>;
  EXPECT_EQ(heat_colour(0.0f), (C{0, 0, 0}));
  EXPECT_EQ(heat_colour(1.0f / 3.0f), (C{255, 0, 0}));
  EXPECT_EQ(heat_colour(2.0f / 3.0f), (C{255, 255, 0}));
  EXPECT_EQ(heat_colour(1.0f), (C{255, 255, 255}));
  EXPECT_EQ(heat_colour(7.0f), (C{255, 255, 255}));
  EXPECT_EQ(heat_colour(std::nanf("")), (C{0, 0, 64}));
}

TEST(Png, HeatmapAndRgbWritersRoundTrip) {
  const fs::path dir = fresh_dir("heatmap");
  write_heatmap_png((dir / "h.png").string(), 2, 1, {0.0f, 1.0f});
  const Image heat = read_png((dir / "h.png").string(), PngEncoding::kLinear);
  EXPECT_EQ(heat.r[0], 0.0f);
  EXPECT_EQ(heat.b[1], 1.0f);
  EXPECT_THROW(write_rgb8_png((dir / "bad.png").string(), 2, 2, {1, 2, 3}), IoError);
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST(Png, UnreadableInputIsAnIoErrorNamingTheFile) {
  const fs::path dir = fresh_dir("bad");
  const std::string missing = (dir / "none.png").string();
  EXPECT_THROW((void)read_png(missing, PngEncoding::kLinear), IoError);
  const std::string truncated = (dir / "cut.png").string();
  write_test_png(truncated, 8, 8, 8, 2, std::vector<unsigned>(192, 7));
  fs::resize_file(truncated, 40);
  try {
    (void)read_png(truncated, PngEncoding::kLinear);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(truncated), std::string::npos) << e.what();
  }
  // A failed write into a missing directory leaves nothing.
  EXPECT_THROW(write_rgb8_png((dir / "no" / "x.png").string(), 1, 1, {0, 0, 0}), IoError);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

}  // namespace
