// One pair of images through the comparison library (shadeproof::compare), its result in
// the harness's terms, and the pictures the report shows of it.
#pragma once

#include "shadeproof/harness/gate.hpp"
#include "shadeproof/harness/results.hpp"
#include "shadeproof/model/image.hpp"

#include <string>

namespace shadeproof::harness {

// False in a build without the comparison library: then nothing can be compared and every
// pair is skipped with that reason.
bool comparison_available();

struct PairOutcome {
  Verdict verdict = Verdict::skipped;
  Metrics metrics;
  std::vector<std::string> failures, warnings;
};

// Compares `b` against `a` (a is the reference: the denominator of relative errors) under
// the gate thresholds. When the sizes differ the pair fails with that reason. If
// `heatmap_png` / `mask_png` are non-empty, the comparison library writes its error heatmap
// and coverage mask there.
PairOutcome compare_pair(const model::Image& a, const model::Image& b,
                         const Thresholds& thresholds, const std::string& heatmap_png = {},
                         const std::string& mask_png = {});

// A floor-ratio pair (thresholds.floor set): coverage, heatmap, mask and the library's
// figures as compare_pair gives them (colour thresholds off), then the floor ratio
// (floor_ratio.hpp) as metrics "ratio_max", "ratio_x", "ratio_y", "ratio_channel",
// "ratio_a", "ratio_truth", "ratio_floor", "ratio_over_pixels", "ratio_compared_pixels".
// The pair fails when more than allow-failures pixels exceed max-ratio, with a reason that
// gives the worst ratio, its pixel and channel and the count.
PairOutcome compare_floor_ratio_pair(const model::Image& truth, const model::Image& a,
                                     const model::Image& floor, const Thresholds& thresholds,
                                     const std::string& heatmap_png = {},
                                     const std::string& mask_png = {});

// The heatmap legend: a horizontal bar of the colour ramp (model::heat_colour) from t = 0 at
// the left to t = 1 at the right, width × height pixels. Each pair's heatmap spans its own
// six decades below its max error (shadeproof::compare::heatmap_scale); the report prints
// the ends ("heatmap_low", "heatmap_high" in the pair's metrics) beside it.
void write_heatmap_scale_png(const std::string& path, int width, int height);

}  // namespace shadeproof::harness
