// Images that show a comparison: the signed difference, an error heatmap, the coverage mask.
#pragma once

#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/model/image.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shadeproof::compare {

// A − B per channel (idiff's sign) on compared pixels, 0 elsewhere; coverage 1 exactly on the
// compared pixels; depth +inf; id the PixelClass of the mask. Differences rounded to float.
model::Image difference_image(const model::Image& a, const model::Image& b,
                              const Comparison& comparison);

// The heatmap's scale: per pixel the largest channel error e, shown on a log scale
// t = log10(e/low)/log10(high/low), clamped to [0, 1], with high the max error and low
// high·10⁻⁶ (six decades). e = 0 is t = 0 (black); pixels not compared are NaN (dark blue).
struct HeatmapScale {
  double low = 0.0, high = 0.0;
};
HeatmapScale heatmap_scale(const Comparison& comparison);
std::vector<float> heatmap_values(const model::Image& a, const model::Image& b,
                                  const Comparison& comparison, const HeatmapScale& scale);

// Colours of the coverage mask, by PixelClass; differing pixels inside a surface (the more
// alarming kind) are drawn at full intensity, differing edge pixels at half.
//   neither: black, both: grey (64), A only: red, B only: blue, different ids: yellow.
std::array<std::uint8_t, 3> mask_colour(PixelClass c, bool edge);
std::vector<std::uint8_t> mask_rgb(const Comparison& comparison);

// Writers (temporary file and rename; IoError naming the file on failure).
void write_difference_exr(const std::string& path, const model::Image& a, const model::Image& b,
                          const Comparison& comparison);
HeatmapScale write_heatmap(const std::string& path, const model::Image& a, const model::Image& b,
                           const Comparison& comparison);
void write_mask(const std::string& path, const Comparison& comparison);

}  // namespace shadeproof::compare
