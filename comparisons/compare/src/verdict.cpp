// The verdict of a comparison (thresholds.hpp states the rules).
#include "shadeproof/compare/comparison.hpp"
#include "shadeproof/compare/format.hpp"

#include <string>

namespace shadeproof::compare {

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass: return "PASS";
    case Verdict::kWarning: return "WARNING";
    case Verdict::kFailure: return "FAILURE";
  }
  return "FAILURE";
}

Comparison compare_images(const model::Image& a, const model::Image& b,
                          const Thresholds& thresholds) {
  Comparison result;
  result.width = a.width;
  result.height = a.height;
  result.thresholds = thresholds;
  result.coverage = compare_coverage(a, b);
  result.colour = compare_colour(a, b, result.coverage.mask, thresholds);

  const ColourErrors& colour = result.colour;
  const double n = static_cast<double>(colour.compared_pixels > 0 ? colour.compared_pixels : 1);
  bool failed = false, warned = false;
  if (colour.fail_pixels > thresholds.allow_failures) {
    if (static_cast<double>(colour.fail_pixels) > thresholds.fail_percent / 100.0 * n) {
      failed = true;
      result.reasons.push_back(count_text(colour.fail_pixels) + " pixels (" +
                               g(colour.fail_percent) + "%) over the fail threshold, more than " +
                               g(thresholds.fail_percent) + "% and more than " +
                               count_text(thresholds.allow_failures) + " allowed");
    }
    if (colour.max_abs > thresholds.hard_fail) {
      failed = true;
      result.reasons.push_back("max error " + g(colour.max_abs) + " over hardfail " +
                               g(thresholds.hard_fail));
    }
  }
  if (!failed) {
    if (static_cast<double>(colour.warn_pixels) > thresholds.warn_percent / 100.0 * n) {
      warned = true;
      result.reasons.push_back(count_text(colour.warn_pixels) + " pixels (" +
                               g(colour.warn_percent) + "%) over the warn threshold, more than " +
                               g(thresholds.warn_percent) + "%");
    }
    if (colour.max_abs > thresholds.hard_warn) {
      warned = true;
      result.reasons.push_back("max error " + g(colour.max_abs) + " over hardwarn " +
                               g(thresholds.hard_warn));
    }
  }
  // A colour threshold never hides a coverage difference.
  const CoverageDifference& coverage = result.coverage;
  if (coverage.differing() > 0) {
    const std::string text = "coverage differs: " + count_text(coverage.only_a) +
                             " pixels covered in A only, " + count_text(coverage.only_b) +
                             " in B only, " + count_text(coverage.id_differs) +
                             " by different primitives (" + count_text(coverage.edge) +
                             " of them at edges)";
    if (thresholds.ignore_coverage) {
      result.reasons.push_back(text + " [ignored]");
    } else {
      failed = true;
      result.reasons.push_back(text);
    }
  }
  result.verdict = failed ? Verdict::kFailure : warned ? Verdict::kWarning : Verdict::kPass;
  return result;
}

}  // namespace shadeproof::compare
