// Pass/warn/fail thresholds of `shadeproof compare`, after OpenImageIO's idiff (2.4).
//
// A compared pixel FAILS when one of its channels c has
//     |a_c − b_c| > fail  and  rel_c > fail_relative  and  ulps_c > fail_ulp
// where rel_c = |a_c − b_c| / ((|a_c| + |b_c|)/2) (0 when both are 0; idiff's definition) and
// an unset fail_ulp is no condition; with fail_steps set, also |a_c − b_c| > fail_steps ·
// step_c, step_c the output step of image B (under test) at that value
// (Thresholds::fail_steps). Every threshold is a tolerance: the pixel fails only when
// it is outside all of them. It WARNS likewise with the warn thresholds. A channel where
// exactly one value is NaN, or the values differ and one is infinite, warns and fails always.
//
// The comparison, with n_fail / n_warn such pixels among N compared ones (N ≥ 1):
//   FAIL    if n_fail > allow_failures and (n_fail > fail_percent/100·N or max error > hard_fail)
//   WARNING else if n_warn > warn_percent/100·N or max error > hard_warn
//   PASS    otherwise;
// and FAIL whenever coverage differs (a pixel covered in one image only, or covered by two
// different primitive ids), unless ignore_coverage.
//
// Deviations from idiff, on purpose: (1) idiff skips the warning test whenever
// n_fail ≤ allow_failures, so with --fail above --warn it never warns; here warnings are
// tested whenever the comparison did not fail. (2) idiff lets NaN match NaN and counts a
// NaN or infinity mismatch in no pixel count (only the max error becomes inf); here NaN is
// never equal and such channels fail. (3) N is the number of pixels compared (covered by
// both with the same id), not width·height; they are equal when nothing differs in coverage.
// (4) Differences are taken in double, not float (exact for most pairs; idiff rounds).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

namespace shadeproof::compare {

struct Thresholds {
  double fail = 1e-6;
  double fail_relative = 0.0;
  double fail_percent = 0.0;
  double hard_fail = std::numeric_limits<double>::infinity();
  std::optional<std::uint64_t> fail_ulp;  // unset: no ULP condition
  double warn = 1e-6;
  double warn_relative = 0.0;
  double warn_percent = 0.0;
  double hard_warn = std::numeric_limits<double>::infinity();
  std::optional<std::uint64_t> warn_ulp;
  std::uint64_t allow_failures = 0;
  bool ignore_coverage = false;
  // Tolerances in units of the output step of image B, the image under test
  // (model::Image::step, e.g. POV-Ray's 16-bit step of the exposure a value came from): a
  // channel is outside it when |a_c − b_c| > steps · step_c(b), one threshold per value.
  // Unset: no condition. Set, image B must have steps (compare_colour throws
  // std::invalid_argument otherwise).
  std::optional<double> fail_steps;
  std::optional<double> warn_steps;
};

enum class Verdict { kPass, kWarning, kFailure };

const char* verdict_name(Verdict verdict);  // "PASS", "WARNING", "FAILURE" (idiff's words)

}  // namespace shadeproof::compare
