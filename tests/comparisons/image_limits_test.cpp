// Image files that declare more pixels than the limits (docs/robustness.md, "Sizes and
// memory") are refused from their header, before a pixel is allocated: by the readers, and
// by `shadeproof compare` with exit 2 naming the file.
#include "shadeproof/compare/image_file.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"

#include "cli_test_support.hpp"
#include "compare_test_support.hpp"

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("shadeproof_image_limits_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xff);
}

void put_chunk(std::string& out, const std::string& type, const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  out += body;
  put_u32(out, static_cast<std::uint32_t>(
                   crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

// A PNG of a few dozen bytes whose header declares width × height RGB pixels.
std::string write_tiny_png(const fs::path& dir, std::uint32_t width, std::uint32_t height) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  put_u32(header, width);
  put_u32(header, height);
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8));
  put_chunk(png, "IEND", "");
  const std::string path = (dir / "tiny.png").string();
  std::ofstream(path, std::ios::binary) << png;
  return path;
}

// An EXR whose header declares width × height (its pixels are never written).
std::string write_header_only_exr(const fs::path& dir, int width, int height) {
  const std::string path = (dir / "huge.exr").string();
  Imf::Header header(width, height);
  header.compression() = Imf::NO_COMPRESSION;
  header.channels().insert("R", Imf::Channel(Imf::FLOAT));
  header.channels().insert("G", Imf::Channel(Imf::FLOAT));
  header.channels().insert("B", Imf::Channel(Imf::FLOAT));
  { Imf::OutputFile file(path.c_str(), header); }
  return path;
}

void expect_declared_size_refused(const std::function<void()>& read, const std::string& path) {
  try {
    read();
    ADD_FAILURE() << "accepted " << path;
  } catch (const model::IoError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;
    EXPECT_NE(message.find("declares"), std::string::npos) << message;
  }
}

TEST(ImageLimits, PngDeclaringTooManyPixelsIsRefusedFromItsHeader) {
  const fs::path dir = fresh_dir("png");
  const std::string path = write_tiny_png(dir, 65536, 65536);
  ASSERT_LT(fs::file_size(path), 80u);
  expect_declared_size_refused([&] { model::read_png(path, model::PngEncoding::kLinear); }, path);
  // A side over 16384 is refused whatever the budget.
  const std::string wide = write_tiny_png(dir, 16385, 1);
  expect_declared_size_refused(
      [&] { model::read_png(wide, model::PngEncoding::kLinear, model::kMaxPixelsLimit); }, wide);
}

TEST(ImageLimits, ExrDeclaringTooManyPixelsIsRefusedFromItsHeader) {
  const fs::path dir = fresh_dir("exr");
  const std::string path = write_header_only_exr(dir, 30000, 30000);
  expect_declared_size_refused([&] { model::read_exr(path); }, path);
  expect_declared_size_refused([&] { compare::read_image(path, model::PngEncoding::kLinear); },
                               path);
}

TEST(ImageLimits, TheBudgetIsTheCallersMaxPixels) {
  const fs::path dir = fresh_dir("budget");
  const std::string path = (dir / "small.exr").string();
  model::write_exr(path, test::flat_image(8, 6, 0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(model::read_exr(path, 48).pixel_count(), 48u);
  expect_declared_size_refused([&] { model::read_exr(path, 47); }, path);
}

TEST(ImageLimits, CompareRefusesThemWithExitTwo) {
  const fs::path dir = fresh_dir("cli");
  const std::string small = (dir / "small.exr").string();
  model::write_exr(small, test::flat_image(8, 6, 0.5f, 0.5f, 0.5f, 1));
  const std::string png = write_tiny_png(dir, 65536, 65536);
  const std::string exr = write_header_only_exr(dir, 30000, 30000);
  for (const auto& [arguments, named] :
       {std::pair{png + " " + small, png}, std::pair{small + " " + exr, exr},
        std::pair{small + " " + small + " --max-pixels 47", small}}) {
    const test::CliRun run = test::run_shadeproof("compare", arguments);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(named), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("declares"), std::string::npos) << run.output;
  }
}

}  // namespace

namespace {

using shadeproof::model::Image;

// The net under every render (docs/robustness.md): NaN and -inf are undefined colours, +inf
// is float32's rounding of a value beyond 3.4e38, and depth is not a colour.
TEST(ColourNet, NanAndMinusInfAreUndefinedPlusInfIsNot) {
  Image image = shadeproof::test::flat_image(4, 3, 0.5f, 0.5f, 0.5f, 1);
  image.depth[0] = INFINITY;
  image.r[1] = INFINITY;
  EXPECT_EQ(shadeproof::model::undefined_colour_problem(image), "");
  image.g[6] = NAN;       // x 2, y 1
  image.b[11] = -INFINITY;
  EXPECT_EQ(shadeproof::model::undefined_colour_problem(image),
            "2 pixels have a NaN or -inf colour, the first at x 2, y 1");
}

}  // namespace
