// fuzz_seeds OUT_DIR: writes the binary seed corpora of the fuzz targets, made by the
// project's own writers (and OpenEXR's and libpng's for the layouts shadeproof reads but
// never writes), so no binary file is kept in the source tree:
//   OUT_DIR/exr/      shadeproof's layout, RGBA in HALF with every compression, tiled, Y only
//                     and an offset data window
//   OUT_DIR/png/      8-bit RGB (shadeproof's previews), grey, grey+alpha, RGBA, 16-bit
//   OUT_DIR/summary/  a summary.json with every kind of record and value
#include "shadeproof/harness/summary_json.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"

#include <ImfRgbaFile.h>
#include <ImfTiledRgbaFile.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace shadeproof;

constexpr int kWidth = 5, kHeight = 3;  // small: a fuzz input is mutated whole

model::Image gradient() {
  model::Image image(kWidth, kHeight);
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    image.r[i] = static_cast<float>(i) / 16.0f;
    image.g[i] = 1.0f - image.r[i];
    image.b[i] = i % 2 ? 0.25f : std::numeric_limits<float>::infinity();
    image.coverage[i] = i % 3 ? 1.0f : 0.0f;
    image.depth[i] = static_cast<float>(i);
    image.id[i] = static_cast<std::uint32_t>(i % 4);
  }
  image.metadata["shadeproof:scene"] = "seed";
  return image;
}

std::vector<Imf::Rgba> rgba_pixels(int width, int height, Imath::Box2i* window, int dx = 0) {
  *window = Imath::Box2i({dx, 0}, {dx + width - 1, height - 1});
  std::vector<Imf::Rgba> pixels(static_cast<std::size_t>(width * height));
  for (std::size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = Imf::Rgba(half(0.1f * static_cast<float>(i)), half(0.5f), half(-1.0f), half(1.0f));
  return pixels;
}

void write_exr_seeds(const fs::path& dir) {
  model::write_exr((dir / "shadeproof.exr").string(), gradient());
  Imath::Box2i window;
  const Imf::Compression compressions[] = {
      Imf::NO_COMPRESSION,  Imf::RLE_COMPRESSION, Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION,
      Imf::PIZ_COMPRESSION, Imf::PXR24_COMPRESSION, Imf::B44_COMPRESSION, Imf::B44A_COMPRESSION,
      Imf::DWAA_COMPRESSION, Imf::DWAB_COMPRESSION};
  for (const Imf::Compression c : compressions) {
    auto pixels = rgba_pixels(kWidth, kHeight, &window, c == Imf::PIZ_COMPRESSION ? 7 : 0);
    Imf::Header header(window, window);
    header.compression() = c;
    Imf::RgbaOutputFile file((dir / ("rgba_half_" + std::to_string(c) + ".exr")).c_str(), header,
                             c == Imf::RLE_COMPRESSION ? Imf::WRITE_Y : Imf::WRITE_RGBA);
    file.setFrameBuffer(pixels.data() - window.min.x, 1, kWidth);
    file.writePixels(kHeight);
  }
  auto pixels = rgba_pixels(kWidth, kHeight, &window);
  Imf::TiledRgbaOutputFile tiled((dir / "tiled.exr").c_str(), kWidth, kHeight, 2, 2,
                                 Imf::ONE_LEVEL, Imf::ROUND_DOWN, Imf::WRITE_RGBA);
  tiled.setFrameBuffer(pixels.data(), 1, kWidth);
  tiled.writeTiles(0, tiled.numXTiles() - 1, 0, tiled.numYTiles() - 1);
}

// libpng's simplified API: one call per layout.
void write_png(const fs::path& path, png_uint_32 format) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = kWidth;
  image.height = kHeight;
  image.format = format;
  std::vector<png_byte> bytes(PNG_IMAGE_SIZE(image));
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<png_byte>(37 * i);
  if (!png_image_write_to_file(&image, path.c_str(), 0, bytes.data(), 0, nullptr))
    throw std::runtime_error(path.string() + ": " + image.message);
}

void write_png_seeds(const fs::path& dir) {
  const model::Image image = gradient();
  model::write_preview_png((dir / "preview.png").string(), image);
  write_png(dir / "grey.png", PNG_FORMAT_GRAY);
  write_png(dir / "grey_alpha.png", PNG_FORMAT_GA);
  write_png(dir / "rgba.png", PNG_FORMAT_RGBA);
  write_png(dir / "rgb16.png", PNG_FORMAT_LINEAR_RGB);
  write_png(dir / "rgba16.png", PNG_FORMAT_LINEAR_RGB_ALPHA);
}

// Two configurations, a scene with a passed and a failed floor-ratio pair, one that failed to
// load and one skipped, with non-finite metrics and unset optional thresholds.
harness::Summary summary() {
  harness::Summary s;
  s.suite = "comparisons/scenes";
  s.gate = "comparisons/scenes/gate.json";
  s.configurations = {{"truth", "reference 113 bits"}, {"fast", "fast path"}};
  harness::SceneRecord scene;
  scene.name = "phong_sphere";
  scene.file = "comparisons/scenes/phong_sphere.json";
  scene.width = kWidth;
  scene.height = kHeight;
  harness::RenderRecord truth;
  truth.configuration = "truth";
  truth.status = harness::RenderStatus::rendered;
  truth.timing = {0.5, 0.25, 1.0, 3};
  truth.preview = "phong_sphere/truth.png";
  harness::RenderRecord fast = truth;
  fast.configuration = "fast";
  fast.error = harness::Metrics{{"max_abs", 1e-3}, {"psnr", std::numeric_limits<double>::infinity()},
                                {"mean_ulp", std::nan("")}};
  scene.renders = {truth, fast};
  harness::PairRecord pair;
  pair.a = "fast";
  pair.verdict = harness::Verdict::pass;
  pair.why = "seed";
  pair.thresholds.hardfail = 0.5;
  pair.thresholds.fail_ulp = 16;
  pair.metrics = *fast.error;
  harness::PairRecord ratio = pair;
  ratio.verdict = harness::Verdict::fail;
  ratio.thresholds.floor = "reference-f32in";
  ratio.thresholds.max_ratio = 2.0;
  ratio.failures = {"max_ratio 3 > 2"};
  ratio.warnings = {"warn"};
  scene.pairs = {pair, ratio};
  harness::SceneRecord broken;
  broken.name = "broken";
  broken.error = "broken.json: /camera: missing";
  harness::SceneRecord skipped;
  skipped.name = "skipped";
  harness::RenderRecord not_expressible;
  not_expressible.configuration = "fast";
  not_expressible.reason = "needs raycast";
  skipped.renders = {not_expressible};
  s.scenes = {broken, scene, skipped};
  harness::tally(s);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds OUT_DIR\n";
    return 2;
  }
  const fs::path out = argv[1];
  try {
    for (const char* sub : {"exr", "png", "summary"}) fs::create_directories(out / sub);
    write_exr_seeds(out / "exr");
    write_png_seeds(out / "png");
    harness::write_summary((out / "summary" / "summary.json").string(), summary());
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
