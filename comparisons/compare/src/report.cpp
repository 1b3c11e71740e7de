// JSON and text reports of a comparison (report.hpp).
#include "shadeproof/compare/report.hpp"

#include "shadeproof/compare/format.hpp"

#include <cmath>

namespace shadeproof::compare {
namespace {

const char* const kChannelNames[3] = {"R", "G", "B"};

nlohmann::json number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

nlohmann::json number(float value) { return number(static_cast<double>(value)); }

nlohmann::json extreme(const Extreme& at) {
  return {{"x", at.x}, {"y", at.y}, {"channel", kChannelNames[at.channel]},
          {"a", number(at.a)}, {"b", number(at.b)}};
}

nlohmann::json optional_ulp(const std::optional<std::uint64_t>& ulp) {
  return ulp ? nlohmann::json(*ulp) : nlohmann::json(nullptr);
}

nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? number(*value) : nlohmann::json(nullptr);
}

nlohmann::json thresholds_json(const Thresholds& t) {
  return {{"fail", number(t.fail)},           {"failrelative", number(t.fail_relative)},
          {"failpercent", number(t.fail_percent)}, {"hardfail", number(t.hard_fail)},
          {"fail_ulp", optional_ulp(t.fail_ulp)},  {"warn", number(t.warn)},
          {"warnrelative", number(t.warn_relative)}, {"warnpercent", number(t.warn_percent)},
          {"hardwarn", number(t.hard_warn)},       {"warn_ulp", optional_ulp(t.warn_ulp)},
          {"allow_failures", t.allow_failures},    {"ignore_coverage", t.ignore_coverage},
          {"fail_steps", optional_number(t.fail_steps)},
          {"warn_steps", optional_number(t.warn_steps)}};
}

std::string at_text(const Extreme& at) {
  return "(" + std::to_string(at.x) + ", " + std::to_string(at.y) + ", " +
         kChannelNames[at.channel] + ")";
}

std::string rgb_text(const std::array<float, 3>& rgb) {
  return float_text(rgb[0]) + ", " + float_text(rgb[1]) + ", " + float_text(rgb[2]);
}

}  // namespace

nlohmann::json to_json(const Comparison& comparison, const std::string& path_a,
                       const std::string& path_b) {
  const ColourErrors& colour = comparison.colour;
  nlohmann::json channels = nlohmann::json::object();
  for (int c = 0; c < 3; ++c) {
    const ChannelErrors& e = colour.channels[static_cast<std::size_t>(c)];
    channels[kChannelNames[c]] = {
        {"max_abs_error", number(e.max_abs)},   {"max_abs_error_at", extreme(e.max_abs_at)},
        {"mean_abs_error", number(e.mean_abs)}, {"rmse", number(e.rmse)},
        {"max_ulp", e.max_ulp},                 {"max_ulp_at", extreme(e.max_ulp_at)},
        {"mean_ulp", number(e.mean_ulp)},       {"max_relative_error", number(e.max_relative)},
        {"max_relative_error_at", extreme(e.max_relative_at)},
        {"nan_values", e.nan_values},           {"nonfinite_mismatches", e.nonfinite_mismatches}};
  }
  nlohmann::json histogram = nlohmann::json::array();
  for (std::uint64_t count : colour.bits_histogram) histogram.push_back(count);
  const CoverageDifference& coverage = comparison.coverage;
  return {
      {"a", path_a},
      {"b", path_b},
      {"width", comparison.width},
      {"height", comparison.height},
      {"verdict", verdict_name(comparison.verdict)},
      {"reasons", comparison.reasons},
      {"thresholds", thresholds_json(comparison.thresholds)},
      {"colour",
       {{"compared_pixels", colour.compared_pixels},
        {"mean_abs_error", number(colour.mean_abs)},
        {"rmse", number(colour.rmse)},
        {"psnr", number(colour.psnr)},
        {"psnr_peak", number(colour.peak)},
        {"max_abs_error", number(colour.max_abs)},
        {"max_abs_error_at", extreme(colour.max_abs_at)},
        {"max_abs_error_rgb_a", {number(colour.max_abs_rgb_a[0]), number(colour.max_abs_rgb_a[1]),
                                 number(colour.max_abs_rgb_a[2])}},
        {"max_abs_error_rgb_b", {number(colour.max_abs_rgb_b[0]), number(colour.max_abs_rgb_b[1]),
                                 number(colour.max_abs_rgb_b[2])}},
        {"max_ulp", colour.max_ulp},
        {"max_ulp_at", extreme(colour.max_ulp_at)},
        {"mean_ulp", number(colour.mean_ulp)},
        {"max_bits_of_error", number(colour.max_bits)},
        {"bits_of_error_histogram", histogram},
        {"bits_of_error_definition",
         "bits = log2(1 + ulps); bin k counts values with k <= bits < k+1"},
        {"max_relative_error", number(colour.max_relative)},
        {"max_relative_error_at", extreme(colour.max_relative_at)},
        {"relative_error_definition", "|a - b| / max(|a|, 2^-10), A the reference"},
        {"threshold_relative_definition", "|a - b| / ((|a| + |b|) / 2), as idiff"},
        {"nan_values", colour.nan_values},
        {"nonfinite_mismatches", colour.nonfinite_mismatches},
        {"max_steps", number(colour.max_steps)},
        {"max_steps_at", extreme(colour.max_steps_at)},
        {"steps_definition", "|a - b| / step(b), B's own output step (its step channels)"},
        {"warn_pixels", colour.warn_pixels},
        {"warn_percent", number(colour.warn_percent)},
        {"fail_pixels", colour.fail_pixels},
        {"fail_percent", number(colour.fail_percent)},
        {"channels", channels}}},
      {"coverage",
       {{"ids_compared", coverage.ids_compared},
        {"ids_not_compared_because", coverage.ids_not_compared_because},
        {"both", coverage.both},
        {"neither", coverage.neither},
        {"only_a", coverage.only_a},
        {"only_b", coverage.only_b},
        {"id_differs", coverage.id_differs},
        {"differing", coverage.differing()},
        {"edge", coverage.edge}}}};
}

void print_summary(std::ostream& out, const Comparison& comparison, const std::string& path_a,
                   const std::string& path_b) {
  const ColourErrors& colour = comparison.colour;
  const Thresholds& t = comparison.thresholds;
  out << "Comparing \"" << path_a << "\" and \"" << path_b << "\": " << comparison.width << " x "
      << comparison.height << ", " << colour.compared_pixels << " pixels compared\n";
  out << "  Mean error = " << g(colour.mean_abs) << '\n';
  out << "  RMS error = " << g(colour.rmse) << '\n';
  out << "  Peak SNR = " << g(colour.psnr) << '\n';
  out << "  Max error  = " << g(colour.max_abs);
  if (colour.max_abs != 0.0) {
    out << " @ " << at_text(colour.max_abs_at) << "  values are " << rgb_text(colour.max_abs_rgb_a)
        << " vs " << rgb_text(colour.max_abs_rgb_b);
  }
  out << '\n';
  out << "  Max ULP = " << colour.max_ulp;
  if (colour.max_ulp != 0) {
    out << " @ " << at_text(colour.max_ulp_at) << "  values are "
        << float_text(colour.max_ulp_at.a) << " vs " << float_text(colour.max_ulp_at.b);
  }
  out << "; mean ULP = " << g(colour.mean_ulp) << "; max bits of error = " << g(colour.max_bits)
      << '\n';
  out << "  Bits of error histogram (log2(1+ulps), bin k = [k, k+1)):";
  int last = 0;
  for (int k = 0; k < kBitsBins; ++k) {
    if (colour.bits_histogram[static_cast<std::size_t>(k)] != 0) last = k;
  }
  for (int k = 0; k <= last; ++k) {
    out << ' ' << k << ':' << colour.bits_histogram[static_cast<std::size_t>(k)];
  }
  out << '\n';
  out << "  Max relative error = " << g(colour.max_relative) << " (|a-b|/max(|a|, 2^-10))";
  if (colour.max_relative != 0.0) out << " @ " << at_text(colour.max_relative_at);
  out << '\n';
  if (colour.nan_values + colour.nonfinite_mismatches > 0) {
    out << "  Non-finite: " << colour.nan_values << " NaN values, "
        << colour.nonfinite_mismatches << " infinity mismatches (counted as failing)\n";
  }
  if (colour.max_steps != 0.0) {
    out << "  Max error in B's steps = " << g(colour.max_steps) << " @ "
        << at_text(colour.max_steps_at) << '\n';
  }
  auto ulp_text = [](const std::optional<std::uint64_t>& ulp) {
    return ulp ? " and " + std::to_string(*ulp) + " ulp" : std::string();
  };
  auto steps_text = [](const std::optional<double>& steps) {
    return steps ? " and " + g(*steps) + " steps" : std::string();
  };
  out << "  " << colour.warn_pixels << " pixels (" << g(colour.warn_percent) << "%) over "
      << g(t.warn) << ulp_text(t.warn_ulp) << steps_text(t.warn_steps) << " (warn)\n";
  out << "  " << colour.fail_pixels << " pixels (" << g(colour.fail_percent) << "%) over "
      << g(t.fail) << ulp_text(t.fail_ulp) << steps_text(t.fail_steps) << " (fail)\n";
  const CoverageDifference& coverage = comparison.coverage;
  out << "  Coverage: " << coverage.only_a << " pixels in A only, " << coverage.only_b
      << " in B only, "
      << (coverage.ids_compared ? std::to_string(coverage.id_differs) + " with different ids"
                                : "ids not compared: " + coverage.ids_not_compared_because)
      << "; " << coverage.edge << " of the " << coverage.differing() << " at edges\n";
  for (const std::string& reason : comparison.reasons) out << "  " << reason << '\n';
  out << verdict_name(comparison.verdict) << '\n';
}

}  // namespace shadeproof::compare
