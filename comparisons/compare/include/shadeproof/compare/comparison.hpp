// Comparing two images: colour error over the pixels both cover, coverage apart, a verdict.
//
// Image A is the reference (its values are the denominators of relative errors), B the image
// under test. Both have the same size (require_same_size). A pixel is covered when its
// coverage is > 0. Primitive ids are compared only when both images carry them (some covered
// pixel with id ≠ 0 in each: ids are primitive + 1, so a covered pixel of an image with ids
// has id ≥ 1).
#pragma once

#include "shadeproof/compare/thresholds.hpp"
#include "shadeproof/model/image.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shadeproof::compare {

// Floor of the reported relative error |a − b| / max(|a|, 2⁻¹⁰): colours below 2⁻¹⁰ (about
// a quarter of an 8-bit step) are judged by their absolute error scaled by 2¹⁰.
inline constexpr double kRelativeErrorFloor = 1.0 / 1024.0;

// Where an extreme was found: pixel, channel (0 R, 1 G, 2 B), the two values there.
struct Extreme {
  int x = 0, y = 0, channel = 0;
  float a = 0.0f, b = 0.0f;
};

struct ChannelErrors {
  double max_abs = 0.0;           // max |a − b| (inf for a non-finite mismatch)
  Extreme max_abs_at;
  double mean_abs = 0.0;          // over the compared pixels
  double rmse = 0.0;
  std::uint64_t max_ulp = 0;      // over values where neither is NaN
  Extreme max_ulp_at;
  double mean_ulp = 0.0;
  double max_relative = 0.0;      // |a − b| / max(|a|, kRelativeErrorFloor), finite values
  Extreme max_relative_at;
  std::uint64_t nan_values = 0;   // values where a or b is NaN (never equal)
  std::uint64_t nonfinite_mismatches = 0;  // values where a ≠ b and one is ±inf
};

// Classes of the coverage mask, one per pixel.
enum class PixelClass : std::uint8_t {
  kNeither = 0,   // covered in neither image
  kBoth = 1,      // covered in both, same id (or ids not compared): colour is compared here
  kOnlyA = 2,     // covered in A only
  kOnlyB = 3,     // covered in B only
  kIdDiffers = 4  // covered in both by different primitives
};

struct CoverageDifference {
  bool ids_compared = false;
  // Why not, when not: "A has no primitive ids (no covered pixel with a non-zero id)", …
  std::string ids_not_compared_because;
  std::uint64_t both = 0, neither = 0, only_a = 0, only_b = 0, id_differs = 0;
  // Differing pixels (only_a, only_b, id_differs) with a 4-neighbour whose coverage or id
  // differs from theirs in A or in B: silhouette and shared-edge pixels, where raster rules
  // decide; the others are interior differences (a missing or extra primitive).
  std::uint64_t edge = 0;
  std::vector<PixelClass> mask;      // width·height
  std::vector<std::uint8_t> is_edge; // width·height, 1 for edge pixels (any class)
  std::uint64_t differing() const { return only_a + only_b + id_differs; }
};

// Bins of the bits-of-error histogram: bin k holds log2(1 + ulps) in [k, k+1), i.e. ulps in
// [2^k − 1, 2^(k+1) − 1); bin 0 is exactly 0 ulps; 33 bins reach every float distance.
inline constexpr int kBitsBins = 33;

struct ColourErrors {
  std::uint64_t compared_pixels = 0;
  std::array<ChannelErrors, 3> channels;
  // Over all three channels (idiff's figures): mean |a − b|, RMSE, PSNR with peak
  // max(1, largest finite |value| compared), the max error with its pixel and both colours.
  double mean_abs = 0.0, rmse = 0.0, psnr = 0.0, peak = 1.0;
  double max_abs = 0.0;
  Extreme max_abs_at;
  std::array<float, 3> max_abs_rgb_a{}, max_abs_rgb_b{};
  std::uint64_t max_ulp = 0;
  Extreme max_ulp_at;
  double mean_ulp = 0.0;
  double max_bits = 0.0;
  std::array<std::uint64_t, kBitsBins> bits_histogram{};
  double max_relative = 0.0;
  Extreme max_relative_at;
  std::uint64_t nan_values = 0, nonfinite_mismatches = 0;
  // When image B (under test) has steps (model::Image::step): the largest |a − b| / step_c(b)
  // (+inf where a value differs with a step of 0), and where.
  double max_steps = 0.0;
  Extreme max_steps_at;
  std::uint64_t warn_pixels = 0, fail_pixels = 0;
  double warn_percent = 0.0, fail_percent = 0.0;
};

struct Comparison {
  int width = 0, height = 0;
  Thresholds thresholds;
  ColourErrors colour;
  CoverageDifference coverage;
  Verdict verdict = Verdict::kPass;
  std::vector<std::string> reasons;  // why it warned or failed, one line each
};

// Throws model::InputError naming `path_b` when the sizes differ.
void require_same_size(const model::Image& a, const std::string& path_a, const model::Image& b,
                       const std::string& path_b);

// Coverage classes and edges (coverage.cpp). Precondition: same size.
CoverageDifference compare_coverage(const model::Image& a, const model::Image& b);

// Colour errors over the pixels of class kBoth (colour_errors.cpp).
ColourErrors compare_colour(const model::Image& a, const model::Image& b,
                            const std::vector<PixelClass>& mask, const Thresholds& thresholds);

// Both, then the verdict (verdict.cpp). Precondition: same size. Never throws on values.
Comparison compare_images(const model::Image& a, const model::Image& b,
                          const Thresholds& thresholds);

}  // namespace shadeproof::compare
