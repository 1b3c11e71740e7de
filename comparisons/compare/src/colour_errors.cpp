// Colour errors over the pixels both images cover (comparison.hpp, thresholds.hpp).
#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/compare/ulp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shadeproof::compare {
namespace {

// Neumaier's compensated sum: the error of the total stays about one ulp of double however
// many pixels are added (a plain double sum of 10⁷ errors could lose ~7 digits' worth of
// small terms next to large ones; idiff batches its sums for the same reason).
struct CompensatedSum {
  double sum = 0.0, compensation = 0.0;
  void add(double x) {
    const double t = sum + x;
    compensation += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + compensation; }
};

struct ChannelSums {
  CompensatedSum abs, squared, ulps;
  std::uint64_t ulp_values = 0;
};

// idiff's relative difference: |a − b| over the mean magnitude, 0 when both are 0.
double idiff_relative(double a, double b, double f) {
  const double mean_magnitude = 0.5 * (std::abs(a) + std::abs(b));
  return mean_magnitude > 0.0 ? f / mean_magnitude : 0.0;
}

// Whether one channel is outside every tolerance of one level (fail or warn); `steps` is
// |a − b| in units of B's step (when B has steps).
bool outside(double f, double relative, std::uint64_t ulps, double steps, double absolute_limit,
             double relative_limit, const std::optional<std::uint64_t>& ulp_limit,
             const std::optional<double>& steps_limit) {
  return f > absolute_limit && relative > relative_limit && (!ulp_limit || ulps > *ulp_limit) &&
         (!steps_limit || steps > *steps_limit);
}

void keep_if_larger(double value, double& best, Extreme& at, int x, int y, int c, float a,
                    float b) {
  if (value > best) {  // strictly: the first occurrence in scan order wins, as in idiff
    best = value;
    at = Extreme{x, y, c, a, b};
  }
}

}  // namespace

ColourErrors compare_colour(const model::Image& a, const model::Image& b,
                            const std::vector<PixelClass>& mask, const Thresholds& thresholds) {
  ColourErrors result;
  std::array<ChannelSums, 3> sums;
  const std::array<const model::Channel<float>*, 3> plane_a = {&a.r, &a.g, &a.b};
  const std::array<const model::Channel<float>*, 3> plane_b = {&b.r, &b.g, &b.b};
  const double inf = std::numeric_limits<double>::infinity();
  if ((thresholds.fail_steps || thresholds.warn_steps) && !b.has_step())
    throw std::invalid_argument(
        "a threshold in steps (fail-steps, warn-steps) needs the step channels of image B "
        "(under test), and it has none");
  const bool steps = b.has_step();

  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = a.index(x, y);
      if (mask[i] != PixelClass::kBoth) continue;
      ++result.compared_pixels;
      bool warned = false, failed = false;
      for (int c = 0; c < 3; ++c) {
        const float va = (*plane_a[static_cast<std::size_t>(c)])[i];
        const float vb = (*plane_b[static_cast<std::size_t>(c)])[i];
        ChannelErrors& channel = result.channels[static_cast<std::size_t>(c)];
        ChannelSums& sum = sums[static_cast<std::size_t>(c)];
        const auto ulps = ulp_distance(va, vb);
        if (!ulps) {  // NaN is never equal: apart from every sum, and always failing
          ++channel.nan_values;
          warned = failed = true;
          continue;
        }
        sum.ulps.add(static_cast<double>(*ulps));
        ++sum.ulp_values;
        ++result.bits_histogram[static_cast<std::size_t>(
            std::min<double>(std::floor(bits_of_error(*ulps)), kBitsBins - 1))];
        if (*ulps > channel.max_ulp) {
          channel.max_ulp = *ulps;
          channel.max_ulp_at = Extreme{x, y, c, va, vb};
        }
        if (*ulps > result.max_ulp) {
          result.max_ulp = *ulps;
          result.max_ulp_at = Extreme{x, y, c, va, vb};
        }
        if (std::isfinite(va) && std::isfinite(vb)) {
          result.peak = std::max({result.peak, std::abs(static_cast<double>(va)),
                                  std::abs(static_cast<double>(vb))});
        }
        if (va == vb) continue;  // also the same infinity: no error
        if (std::isinf(va) || std::isinf(vb)) {
          ++channel.nonfinite_mismatches;
          keep_if_larger(inf, channel.max_abs, channel.max_abs_at, x, y, c, va, vb);
          keep_if_larger(inf, result.max_abs, result.max_abs_at, x, y, c, va, vb);
          warned = failed = true;
          continue;
        }
        // The difference of two floats in double: exact unless their exponents are more than
        // 29 apart, and then within half an ulp of double.
        const double da = static_cast<double>(va), db = static_cast<double>(vb);
        const double f = std::abs(da - db);
        sum.abs.add(f);
        sum.squared.add(f * f);
        keep_if_larger(f, channel.max_abs, channel.max_abs_at, x, y, c, va, vb);
        keep_if_larger(f, result.max_abs, result.max_abs_at, x, y, c, va, vb);
        const double floored = f / std::max(std::abs(da), kRelativeErrorFloor);
        keep_if_larger(floored, channel.max_relative, channel.max_relative_at, x, y, c, va, vb);
        keep_if_larger(floored, result.max_relative, result.max_relative_at, x, y, c, va, vb);
        const double relative = idiff_relative(da, db, f);
        double in_steps = 0.0;
        if (steps) {
          const double step = b.step[static_cast<std::size_t>(c)][i];
          in_steps = step > 0.0 ? f / step : inf;
          keep_if_larger(in_steps, result.max_steps, result.max_steps_at, x, y, c, va, vb);
        }
        warned = warned || outside(f, relative, *ulps, in_steps, thresholds.warn,
                                   thresholds.warn_relative, thresholds.warn_ulp,
                                   thresholds.warn_steps);
        failed = failed || outside(f, relative, *ulps, in_steps, thresholds.fail,
                                   thresholds.fail_relative, thresholds.fail_ulp,
                                   thresholds.fail_steps);
      }
      result.warn_pixels += warned ? 1 : 0;
      result.fail_pixels += failed ? 1 : 0;
    }
  }

  // Means are over every compared value, skipped non-finite ones included (as idiff does).
  const double n = static_cast<double>(std::max<std::uint64_t>(result.compared_pixels, 1));
  CompensatedSum total_abs, total_squared, total_ulps;
  std::uint64_t ulp_values = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    ChannelErrors& channel = result.channels[c];
    channel.mean_abs = sums[c].abs.value() / n;
    channel.rmse = std::sqrt(sums[c].squared.value() / n);
    channel.mean_ulp =
        sums[c].ulp_values ? sums[c].ulps.value() / static_cast<double>(sums[c].ulp_values) : 0.0;
    total_abs.add(sums[c].abs.value());
    total_squared.add(sums[c].squared.value());
    total_ulps.add(sums[c].ulps.value());
    ulp_values += sums[c].ulp_values;
    result.nan_values += channel.nan_values;
    result.nonfinite_mismatches += channel.nonfinite_mismatches;
  }
  result.mean_abs = total_abs.value() / (3.0 * n);
  result.rmse = std::sqrt(total_squared.value() / (3.0 * n));
  result.psnr = result.rmse > 0.0 ? 20.0 * std::log10(result.peak / result.rmse) : inf;
  result.mean_ulp = ulp_values ? total_ulps.value() / static_cast<double>(ulp_values) : 0.0;
  result.max_bits = bits_of_error(result.max_ulp);
  result.warn_percent = 100.0 * static_cast<double>(result.warn_pixels) / n;
  result.fail_percent = 100.0 * static_cast<double>(result.fail_pixels) / n;
  if (result.max_abs > 0.0) {
    const std::size_t i = a.index(result.max_abs_at.x, result.max_abs_at.y);
    result.max_abs_rgb_a = {a.r[i], a.g[i], a.b[i]};
    result.max_abs_rgb_b = {b.r[i], b.g[i], b.b[i]};
  }
  return result;
}

}  // namespace shadeproof::compare
