// The image every backend produces: planar float32 RGB plus coverage, primitive id and depth.
#pragma once

#include <boost/align/aligned_allocator.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace shadeproof::model {

// A channel's storage: aligned to a cache line (64 bytes), so that a renderer may write whole
// lines with streaming stores wherever a row starts on one.
template <class T>
using Channel = std::vector<T, boost::alignment::aligned_allocator<T, 64>>;

// Size limits (docs/robustness.md, "Sizes and memory"). A camera's width and height are at
// most kMaxImageSide; an image holds at most a pixel budget of kDefaultMaxPixels unless a
// command's --max-pixels sets another, never above kMaxPixelsLimit. Readers check the size a
// file declares against the budget before allocating anything.
constexpr int kMaxImageSide = 16384;
constexpr std::uint64_t kDefaultMaxPixels = std::uint64_t{16} * 1024 * 1024;
constexpr std::uint64_t kMaxPixelsLimit =
    static_cast<std::uint64_t>(kMaxImageSide) * static_cast<std::uint64_t>(kMaxImageSide);

// "" when a width × height image fits the limits above and `max_pixels`, else the problem
// ("declares 65536x65536 = 4294967296 pixels, over the budget of 16777216 (--max-pixels)").
std::string image_size_problem(std::uint64_t width, std::uint64_t height,
                               std::uint64_t max_pixels);

// Pixel (x, y) is at index y·width + x, y = 0 the top row.
struct Image {
  int width = 0;
  int height = 0;
  Channel<float> r, g, b;          // linear RGB, unclamped
  Channel<float> coverage;         // 1 where a primitive covers the pixel centre, else 0
  Channel<std::uint32_t> id;       // primitive id + 1 (scene.hpp), 0 = background
  Channel<float> depth;            // view-space depth along the view direction; +inf = none
  std::map<std::string, std::string> metadata;  // written as EXR string attributes
  // The output step of each R, G, B value, where a backend can deliver values only on a grid
  // (POV-Ray: the 16-bit step of the exposure the value was read from, docs/povray.md): the
  // value is the true one rounded to the nearest multiple of its step. Empty (all three) when
  // the values are as computed; else each holds width·height finite values ≥ 0. EXR channels
  // step.R, step.G, step.B (FLOAT). A gate pair's fail-steps is measured in it.
  std::array<Channel<float>, 3> step;
  bool has_step() const { return !step[0].empty(); }

  Image() = default;
  Image(int w, int h) { resize(w, h); }

  void resize(int w, int h) {
    width = w;
    height = h;
    const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    r.assign(n, 0.0f);
    g.assign(n, 0.0f);
    b.assign(n, 0.0f);
    coverage.assign(n, 0.0f);
    id.assign(n, 0u);
    depth.assign(n, std::numeric_limits<float>::infinity());
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  std::size_t pixel_count() const { return r.size(); }
};

// "" when every R, G and B value is a number ≥ 0 or +inf, else how many pixels hold a NaN or
// a negative infinity and where the first is ("3 pixels have a NaN or -inf colour, the first
// at x 4, y 7"). +inf is the documented float32 rounding of a value beyond 3.4e38 (a traced
// path whose weights compound past it); NaN and -inf have no meaning in a colour.
std::string undefined_colour_problem(const Image& image);

// OpenEXR I/O (exr.cpp). Channels: R, G, B, A (coverage), Z (depth) as FLOAT, id as UINT,
// and step.R, step.G, step.B (FLOAT) when the image has steps.
// write_exr writes to a temporary file beside `path` and renames it, so a failed write
// leaves nothing behind. Both throw IoError (errors.hpp) naming the file and the problem.
void write_exr(const std::string& path, const Image& image);
// Reads any float/half EXR: R, G, B required (Y alone is taken as grey); A, Z and id when
// present (a missing A means every pixel covered, a missing id means 0 everywhere), and the
// steps when all three step channels are there (each value finite and ≥ 0, else IoError).
// Files declaring a size beyond image_size_problem's limits are refused before any pixel is
// allocated.
Image read_exr(const std::string& path, std::uint64_t max_pixels = kDefaultMaxPixels);
// The same for the bytes of an EXR file already in memory; `name` names it in messages.
Image read_exr_bytes(const std::string& bytes, const std::string& name,
                     std::uint64_t max_pixels = kDefaultMaxPixels);

}  // namespace shadeproof::model
