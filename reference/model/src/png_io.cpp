// PNG reading and writing (png_io.hpp) with libpng's classic API.
//
// libpng reports errors by longjmp. Each function that calls setjmp below holds no C++ object
// of its own (only references to objects of its caller and plain pointers), so the jump never
// skips a destructor; the C++ wrappers turn the recorded message into an IoError.
#include "shadeproof/model/png_io.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace shadeproof::model {

float srgb_encode(float linear) {
  if (!(linear > 0.0f)) return 0.0f;  // also NaN
  const double c = std::min(static_cast<double>(linear), 1.0);
  return static_cast<float>(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

float srgb_decode(float encoded) {
  if (!(encoded > 0.0f)) return 0.0f;
  const double c = std::min(static_cast<double>(encoded), 1.0);
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

std::array<std::uint8_t, 3> heat_colour(float t) {
  if (std::isnan(t)) return {0, 0, 64};
  const double s = std::clamp(static_cast<double>(t), 0.0, 1.0) * 3.0;
  auto ramp = [](double x) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(x, 0.0, 1.0)));
  };
  return {ramp(s), ramp(s - 1.0), ramp(s - 2.0)};
}

namespace {

struct PngMessage {
  char text[512] = "unknown libpng error";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* out = static_cast<PngMessage*>(png_get_error_ptr(png));
  std::snprintf(out->text, sizeof out->text, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// Decoded samples, 16 bits wide whatever the file's depth.
struct RawPng {
  png_uint_32 width = 0, height = 0;
  int channels = 0;     // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  int bit_depth = 0;    // 8 or 16 after expansion
  std::vector<png_bytep> rows;
  std::vector<png_byte> bytes;
};

// Whether the declared size is over the limits, the problem then in `message`. A function of
// its own: the string it holds is gone before decode_png may jump.
bool size_refused(const RawPng& raw, std::uint64_t max_pixels, PngMessage& message) {
  const std::string problem = image_size_problem(raw.width, raw.height, max_pixels);
  if (problem.empty()) return false;
  std::snprintf(message.text, sizeof message.text, "%s", problem.c_str());
  return true;
}

bool decode_png(std::FILE* file, RawPng& raw, PngMessage& message, std::uint64_t max_pixels) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error,
                                           on_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const int colour_type = png_get_color_type(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // host (little-endian) order
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  raw.width = png_get_image_width(png, info);
  raw.height = png_get_image_height(png, info);
  raw.channels = png_get_channels(png, info);
  raw.bit_depth = png_get_bit_depth(png, info);
  // Checked before the rows are allocated: a 69-byte file may declare 65536 × 65536.
  if (raw.width == 0 || raw.height == 0) png_error(png, "image of zero size");
  if (size_refused(raw, max_pixels, message)) png_longjmp(png, 1);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  raw.bytes.resize(row_bytes * raw.height);
  raw.rows.resize(raw.height);
  for (png_uint_32 y = 0; y < raw.height; ++y) raw.rows[y] = raw.bytes.data() + y * row_bytes;
  png_read_image(png, raw.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool encode_png(std::FILE* file, int width, int height, const std::vector<png_bytep>& rows,
                PngMessage& message) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error,
                                            on_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Both entry points: reads and closes `file`; `path` names it in messages.
Image read_png_stream(std::FILE* file, const std::string& path, PngEncoding encoding,
                      std::uint64_t max_pixels) {
  png_byte signature[8] = {};
  const bool is_png = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
  std::rewind(file);
  RawPng raw;
  PngMessage message;
  const bool ok = is_png && decode_png(file, raw, message, max_pixels);
  std::fclose(file);
  if (!is_png) throw IoError(path + ": not a PNG file");
  if (!ok) throw IoError(path + ": cannot read PNG file: " + message.text);

  Image image(static_cast<int>(raw.width), static_cast<int>(raw.height));
  const int max_code = raw.bit_depth == 16 ? 65535 : 255;
  // c = v/max_code: the quotient of two small integers, rounded once to float.
  auto code = [&](std::size_t pixel, int channel) {
    const std::size_t k = pixel * static_cast<std::size_t>(raw.channels) +
                          static_cast<std::size_t>(channel);
    unsigned v;
    if (raw.bit_depth == 16) {
      std::uint16_t s;
      std::memcpy(&s, raw.bytes.data() + 2 * k, sizeof s);
      v = s;
    } else {
      v = raw.bytes[k];
    }
    return static_cast<float>(static_cast<double>(v) / max_code);
  };
  auto colour = [&](float c) { return encoding == PngEncoding::kSrgb ? srgb_decode(c) : c; };
  const bool rgb = raw.channels >= 3;
  const bool alpha = raw.channels == 2 || raw.channels == 4;
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    image.r[i] = colour(code(i, 0));
    image.g[i] = rgb ? colour(code(i, 1)) : image.r[i];
    image.b[i] = rgb ? colour(code(i, 2)) : image.r[i];
    image.coverage[i] = alpha ? code(i, raw.channels - 1) : 1.0f;
  }
  return image;
}

}  // namespace

Image read_png(const std::string& path, PngEncoding encoding, std::uint64_t max_pixels) {
  return read_png_stream(open_input_file(path), path, encoding, max_pixels);  // regular only
}

Image read_png_bytes(const std::string& bytes, const std::string& name, PngEncoding encoding,
                     std::uint64_t max_pixels) {
  if (bytes.empty()) throw IoError(name + ": not a PNG file");  // fmemopen refuses size 0
  // Read only: fmemopen's "r" mode never writes through the pointer.
  std::FILE* file = fmemopen(const_cast<char*>(bytes.data()), bytes.size(), "r");
  if (file == nullptr) throw IoError(name + ": cannot read PNG data: " + std::strerror(errno));
  return read_png_stream(file, name, encoding, max_pixels);
}

void write_rgb8_png(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw IoError(path + ": cannot write a PNG of " + std::to_string(width) + "x" +
                  std::to_string(height) + " pixels from " + std::to_string(rgb.size()) +
                  " bytes");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(
        rgb.data() + 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(y));
  }
  OutputFile output(path);
  const std::string& temporary = output.path();
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw IoError(path + ": cannot create " + temporary + ": " + std::strerror(errno));
  }
  PngMessage message;
  const bool encoded = encode_png(file, width, height, rows, message);
  const bool closed = std::fclose(file) == 0;
  std::string problem;
  if (!encoded) {
    problem = std::string("cannot write PNG file: ") + message.text;
  } else if (!closed) {
    problem = "cannot write PNG file: " + std::string(std::strerror(errno));
  }
  if (!problem.empty()) throw IoError(path + ": " + problem);
  output.commit();
}

void write_preview_png(const std::string& path, const Image& image) {
  std::vector<std::uint8_t> rgb(3 * image.pixel_count());
  auto to8 = [](float c) {
    return static_cast<std::uint8_t>(std::lround(255.0 * static_cast<double>(srgb_encode(c))));
  };
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    rgb[3 * i + 0] = to8(image.r[i]);
    rgb[3 * i + 1] = to8(image.g[i]);
    rgb[3 * i + 2] = to8(image.b[i]);
  }
  write_rgb8_png(path, image.width, image.height, rgb);
}

void write_heatmap_png(const std::string& path, int width, int height,
                       const std::vector<float>& t) {
  std::vector<std::uint8_t> rgb(3 * t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto c = heat_colour(t[i]);
    std::copy(c.begin(), c.end(), rgb.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  write_rgb8_png(path, width, height, rgb);
}

}  // namespace shadeproof::model
