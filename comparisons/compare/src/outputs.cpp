// Difference, heatmap and mask images of a comparison (outputs.hpp).
#include "shadeproof/compare/outputs.hpp"

#include "shadeproof/model/png_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadeproof::compare {

model::Image difference_image(const model::Image& a, const model::Image& b,
                              const Comparison& comparison) {
  model::Image diff(a.width, a.height);
  const auto& mask = comparison.coverage.mask;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    diff.id[i] = static_cast<std::uint32_t>(mask[i]);
    if (mask[i] != PixelClass::kBoth) continue;
    diff.r[i] = a.r[i] - b.r[i];
    diff.g[i] = a.g[i] - b.g[i];
    diff.b[i] = a.b[i] - b.b[i];
    diff.coverage[i] = 1.0f;
  }
  diff.metadata["shadeproof:content"] = "difference A - B; id = coverage class";
  return diff;
}

HeatmapScale heatmap_scale(const Comparison& comparison) {
  HeatmapScale scale;
  const double max = comparison.colour.max_abs;
  // An infinite max error would flatten everything else: use the largest finite error then.
  scale.high = std::isfinite(max) ? max : 0.0;
  if (!std::isfinite(max)) {
    for (const auto& channel : comparison.colour.channels) {
      if (std::isfinite(channel.max_abs)) scale.high = std::max(scale.high, channel.max_abs);
    }
  }
  scale.low = scale.high * 1e-6;
  return scale;
}

std::vector<float> heatmap_values(const model::Image& a, const model::Image& b,
                                  const Comparison& comparison, const HeatmapScale& scale) {
  std::vector<float> t(a.pixel_count(), std::numeric_limits<float>::quiet_NaN());
  const auto& mask = comparison.coverage.mask;
  const double decades = scale.high > 0.0 ? std::log10(scale.high / scale.low) : 1.0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    if (mask[i] != PixelClass::kBoth) continue;
    double e = 0.0;
    bool nan = false;
    for (auto plane : {&model::Image::r, &model::Image::g, &model::Image::b}) {
      const double d =
          std::abs(static_cast<double>((a.*plane)[i]) - static_cast<double>((b.*plane)[i]));
      if (std::isnan(d)) nan = true;
      e = std::max(e, d);
    }
    if (nan || std::isinf(e)) {
      t[i] = 1.0f;  // the worst colour
    } else if (e > 0.0 && scale.high > 0.0) {
      t[i] = static_cast<float>(std::clamp(std::log10(e / scale.low) / decades, 0.0, 1.0));
    } else {
      t[i] = 0.0f;
    }
  }
  return t;
}

std::array<std::uint8_t, 3> mask_colour(PixelClass c, bool edge) {
  const std::uint8_t full = edge ? 128 : 255;
  switch (c) {
    case PixelClass::kNeither: return {0, 0, 0};
    case PixelClass::kBoth: return {64, 64, 64};
    case PixelClass::kOnlyA: return {full, 0, 0};
    case PixelClass::kOnlyB: return {0, 0, full};
    case PixelClass::kIdDiffers: return {full, full, 0};
  }
  return {255, 0, 255};
}

std::vector<std::uint8_t> mask_rgb(const Comparison& comparison) {
  const auto& mask = comparison.coverage.mask;
  std::vector<std::uint8_t> rgb(3 * mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const auto c = mask_colour(mask[i], comparison.coverage.is_edge[i] != 0);
    std::copy(c.begin(), c.end(), rgb.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  return rgb;
}

void write_difference_exr(const std::string& path, const model::Image& a, const model::Image& b,
                          const Comparison& comparison) {
  model::write_exr(path, difference_image(a, b, comparison));
}

HeatmapScale write_heatmap(const std::string& path, const model::Image& a, const model::Image& b,
                           const Comparison& comparison) {
  const HeatmapScale scale = heatmap_scale(comparison);
  model::write_heatmap_png(path, a.width, a.height, heatmap_values(a, b, comparison, scale));
  return scale;
}

void write_mask(const std::string& path, const Comparison& comparison) {
  model::write_rgb8_png(path, comparison.width, comparison.height, mask_rgb(comparison));
}

}  // namespace shadeproof::compare
