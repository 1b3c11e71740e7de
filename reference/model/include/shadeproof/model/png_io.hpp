// PNG I/O of model::Image (png_io.cpp): 8/16-bit input in either encoding, 8-bit previews.
//
// Images are linear RGB floats (image.hpp); a PNG holds integers v in [0, 2^bits − 1]. On
// input the code value is c = v/(2^bits − 1), rounded once to float from the exact quotient,
// then taken as linear (c itself) or decoded from sRGB. Alpha, when present, is never
// encoded: it becomes the coverage channel as it is. Without alpha every pixel is covered.
// Depth is +inf and id 0 (a PNG has neither).
#pragma once

#include "shadeproof/model/image.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shadeproof::model {

enum class PngEncoding { kLinear, kSrgb };

// sRGB transfer function (IEC 61966-2-1), encode: linear → code value, for c in [0, 1]:
//   c ≤ 0.0031308: 12.92·c;  else 1.055·c^(1/2.4) − 0.055.
// Evaluated in double, rounded once: within 0.5 ulp of float of the exact curve up to pow's
// error (glibc pow < 1 ulp of double). Values outside [0, 1] are clamped first; NaN gives 0.
float srgb_encode(float linear);
// sRGB decode: code value → linear, for c in [0, 1]:
//   c ≤ 0.04045: c/12.92;  else ((c + 0.055)/1.055)^2.4.   Same accuracy and clamping.
float srgb_decode(float encoded);

// Reads grey, grey+alpha, RGB, RGBA (and palette, expanded) PNGs of 1–16 bits per sample.
// Throws IoError naming the file and libpng's message on any failure.
// A PNG declaring more than `max_pixels` (or a side over kMaxImageSide) is refused before its
// rows are allocated.
Image read_png(const std::string& path, PngEncoding encoding,
               std::uint64_t max_pixels = kDefaultMaxPixels);
// The same for the bytes of a PNG file already in memory; `name` names it in messages.
Image read_png_bytes(const std::string& bytes, const std::string& name, PngEncoding encoding,
                     std::uint64_t max_pixels = kDefaultMaxPixels);

// Writes an 8-bit RGB PNG from `rgb` (3·width·height bytes, rows top to bottom). Writes a
// temporary file beside `path` and renames it; throws IoError naming the file on failure.
void write_rgb8_png(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgb);

// The preview of an image: each channel clamped to [0, 1], sRGB-encoded, rounded to 8 bits
// (round(255·srgb_encode(c))). Uncovered pixels are written as they are.
void write_preview_png(const std::string& path, const Image& image);

// Heatmap colour of t in [0, 1] (clamped): black → red → yellow → white, each primary rising
// linearly over one third (luminance increases monotonically). NaN is "no value": dark blue.
std::array<std::uint8_t, 3> heat_colour(float t);

// Writes `t` (width·height values, normally in [0, 1], NaN for "no value") through
// heat_colour as an 8-bit RGB PNG.
void write_heatmap_png(const std::string& path, int width, int height,
                       const std::vector<float>& t);

}  // namespace shadeproof::model
