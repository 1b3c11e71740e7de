// The harness's side of a comparison: thresholds translated for shadeproof::compare, its
// figures copied into Metrics. No metric and no picture of one is computed here: the
// comparison library is the only implementation.
#include "shadeproof/harness/pair_compare.hpp"

#include "shadeproof/harness/floor_ratio.hpp"
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/model/png_io.hpp"

#if SHADEPROOF_HARNESS_HAVE_COMPARE
#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/compare/outputs.hpp"
#endif

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadeproof::harness {

void write_heatmap_scale_png(const std::string& path, int width, int height) {
  std::vector<float> t(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      t[static_cast<std::size_t>(y * width + x)] =
          static_cast<float>((x + 0.5) / static_cast<double>(width));
    }
  }
  model::write_heatmap_png(path, width, height, t);
}

#if SHADEPROOF_HARNESS_HAVE_COMPARE

bool comparison_available() { return true; }

namespace {

compare::Thresholds library_thresholds(const Thresholds& t) {
  compare::Thresholds out;
  out.fail = t.fail;
  out.fail_relative = t.failrelative;
  out.fail_percent = t.failpercent;
  out.hard_fail = t.hardfail.value_or(std::numeric_limits<double>::infinity());
  out.fail_ulp = t.fail_ulp;
  // No warn threshold of its own: warnings are failures below the allowances only.
  out.warn = t.warn.value_or(t.fail);
  out.warn_relative = t.warn ? t.warnrelative : std::max(t.warnrelative, t.failrelative);
  out.warn_percent = t.warnpercent;
  out.hard_warn = t.hardwarn.value_or(std::numeric_limits<double>::infinity());
  out.warn_ulp = t.warn ? t.warn_ulp : (t.warn_ulp ? t.warn_ulp : t.fail_ulp);
  if (t.fail_steps) {  // judged in a's steps alone (gate.hpp)
    out.fail = out.warn = 0.0;
    out.fail_relative = out.warn_relative = 0.0;
    out.fail_ulp = out.warn_ulp = std::nullopt;
    out.fail_steps = t.fail_steps;
    out.warn_steps = t.warn_steps.value_or(*t.fail_steps);
  }
  out.allow_failures = t.allow_failures;
  // With an allowance, coverage is judged here against it; without one the library fails
  // any coverage difference itself.
  out.ignore_coverage = t.allow_coverage > 0;
  return out;
}

Metrics metrics_of(const compare::Comparison& c) {
  const auto& e = c.colour;
  const auto& v = c.coverage;
  auto d = [](auto x) { return static_cast<double>(x); };
  return Metrics{{"compared_pixels", d(e.compared_pixels)},
                 {"max_abs", e.max_abs},
                 {"max_abs_x", d(e.max_abs_at.x)},
                 {"max_abs_y", d(e.max_abs_at.y)},
                 {"max_abs_channel", d(e.max_abs_at.channel)},
                 {"max_abs_a", d(e.max_abs_at.a)},
                 {"max_abs_b", d(e.max_abs_at.b)},
                 {"mean_abs", e.mean_abs},
                 {"rmse", e.rmse},
                 {"psnr", e.psnr},
                 {"max_ulp", d(e.max_ulp)},
                 {"mean_ulp", e.mean_ulp},
                 {"max_bits", e.max_bits},
                 {"max_relative", e.max_relative},
                 {"nan_values", d(e.nan_values)},
                 {"nonfinite_mismatches", d(e.nonfinite_mismatches)},
                 {"fail_pixels", d(e.fail_pixels)},
                 {"fail_percent", e.fail_percent},
                 {"warn_pixels", d(e.warn_pixels)},
                 {"warn_percent", e.warn_percent},
                 {"coverage_only_a", d(v.only_a)},
                 {"coverage_only_b", d(v.only_b)},
                 {"coverage_id_differs", d(v.id_differs)},
                 {"coverage_edge", d(v.edge)},
                 {"max_steps", e.max_steps},
                 {"max_steps_x", d(e.max_steps_at.x)},
                 {"max_steps_y", d(e.max_steps_at.y)},
                 {"max_steps_channel", d(e.max_steps_at.channel)},
                 {"max_steps_a", d(e.max_steps_at.a)},
                 {"max_steps_b", d(e.max_steps_at.b)}};
}

}  // namespace

PairOutcome compare_pair(const model::Image& a, const model::Image& b,
                         const Thresholds& thresholds, const std::string& heatmap_png,
                         const std::string& mask_png) {
  PairOutcome out;
  if (a.width != b.width || a.height != b.height) {
    out.verdict = Verdict::fail;
    out.failures.push_back("size differs: " + std::to_string(a.width) + "×" +
                           std::to_string(a.height) + " against " + std::to_string(b.width) +
                           "×" + std::to_string(b.height));
    return out;
  }
  if (thresholds.fail_steps && !b.has_step()) {  // b: the gate's a, under test
    out.verdict = Verdict::fail;
    out.failures.push_back("a delivers no output steps (step.R, step.G, step.B), which "
                           "fail-steps is measured in");
    return out;
  }
  const compare::Comparison c = compare::compare_images(a, b, library_thresholds(thresholds));
  out.metrics = metrics_of(c);
  out.verdict = c.verdict == compare::Verdict::kFailure   ? Verdict::fail
                : c.verdict == compare::Verdict::kWarning ? Verdict::warn
                                                          : Verdict::pass;
  for (const std::string& reason : c.reasons) {
    // The library's note on an ignored coverage difference: judged below instead.
    if (reason.ends_with("[ignored]")) continue;
    (out.verdict == Verdict::fail ? out.failures : out.warnings).push_back(reason);
  }
  const std::uint64_t differing = c.coverage.differing();
  if (thresholds.allow_coverage > 0 && differing > thresholds.allow_coverage) {
    out.verdict = Verdict::fail;
    out.failures.push_back(
        "coverage differs in " + std::to_string(differing) + " pixels (" +
        std::to_string(c.coverage.only_a) + " only in a, " + std::to_string(c.coverage.only_b) +
        " only in b, " + std::to_string(c.coverage.id_differs) + " other primitive; " +
        std::to_string(c.coverage.edge) + " on edges) > allow-coverage " +
        std::to_string(thresholds.allow_coverage));
  }
  if (!heatmap_png.empty()) {
    const compare::HeatmapScale scale = compare::write_heatmap(heatmap_png, a, b, c);
    out.metrics["heatmap_low"] = scale.low;
    out.metrics["heatmap_high"] = scale.high;
  }
  if (!mask_png.empty()) compare::write_mask(mask_png, c);
  return out;
}

PairOutcome compare_floor_ratio_pair(const model::Image& truth, const model::Image& a,
                                     const model::Image& floor, const Thresholds& thresholds,
                                     const std::string& heatmap_png,
                                     const std::string& mask_png) {
  if (floor.width != truth.width || floor.height != truth.height) {
    PairOutcome out;
    out.verdict = Verdict::fail;
    out.failures.push_back("the floor's size differs: " + std::to_string(floor.width) + "×" +
                           std::to_string(floor.height) + " against " +
                           std::to_string(truth.width) + "×" + std::to_string(truth.height));
    return out;
  }
  // The library judges coverage only: no colour threshold can fail (NaN and lone infinities
  // still do, and the ratio below counts them too).
  Thresholds coverage_only;
  coverage_only.fail = std::numeric_limits<double>::infinity();
  coverage_only.allow_failures = thresholds.allow_failures;
  coverage_only.allow_coverage = thresholds.allow_coverage;
  PairOutcome out = compare_pair(truth, a, coverage_only, heatmap_png, mask_png);
  if (a.width != truth.width || a.height != truth.height) return out;
  const double max_ratio = thresholds.max_ratio.value_or(std::numeric_limits<double>::infinity());
  const FloorRatio r =
      floor_ratio(truth, a, floor, thresholds.floor_factor, thresholds.floor_ulp, max_ratio);
  auto d = [](auto x) { return static_cast<double>(x); };
  out.metrics["ratio_max"] = r.max;
  out.metrics["ratio_x"] = r.x;
  out.metrics["ratio_y"] = r.y;
  out.metrics["ratio_channel"] = r.channel;
  out.metrics["ratio_a"] = r.a;
  out.metrics["ratio_truth"] = r.truth;
  out.metrics["ratio_floor"] = r.floor;
  out.metrics["ratio_over_pixels"] = d(r.over_pixels);
  out.metrics["ratio_compared_pixels"] = d(r.compared_pixels);
  if (r.over_pixels > thresholds.allow_failures) {
    out.verdict = Verdict::fail;
    out.failures.push_back(
        std::to_string(r.over_pixels) + " pixels with |a − b| / (" +
        format_short(thresholds.floor_factor) + "·|floor − b| + " +
        format_short(thresholds.floor_ulp) + " ulp) > max-ratio " + format_short(max_ratio) +
        " (allow-failures " + std::to_string(thresholds.allow_failures) + "); worst " +
        format_short(r.max) + " at (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
        ") " + std::string(1, "RGB"[r.channel]) + ": a " + format_short(r.a) + ", b " + format_short(r.truth) +
        ", floor " + format_short(r.floor));
  }
  return out;
}

#else  // no comparison library in this build

bool comparison_available() { return false; }

PairOutcome compare_pair(const model::Image&, const model::Image&, const Thresholds&,
                         const std::string&, const std::string&) {
  return {};
}

PairOutcome compare_floor_ratio_pair(const model::Image&, const model::Image&,
                                     const model::Image&, const Thresholds&, const std::string&,
                                     const std::string&) {
  return {};
}

#endif

}  // namespace shadeproof::harness
