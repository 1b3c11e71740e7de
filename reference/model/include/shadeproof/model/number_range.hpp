// The range a number must lie in, one type for every check of a number that is not a scene
// field (those are json_field.hpp's): the command line's numeric options
// (comparisons/cli/command.hpp) and the gate file's thresholds (comparisons/harness/gate.cpp),
// which share the threshold ranges below. docs/robustness.md lists them all.
#pragma once

#include "shadeproof/model/image.hpp"

#include <limits>
#include <string>

namespace shadeproof::model {

struct NumberRange {
  double lo = 0, hi = 0;
  bool lo_open = false;  // (lo, hi] instead of [lo, hi]
  bool whole = false;    // a whole number

  // False for NaN, a fraction where `whole`, and anything outside. ±inf is inside only where
  // the range reaches it (hi = inf).
  bool contains(double x) const;
  // "in [0, 100]", "in (0, 1e+06]", "in [0, inf]".
  std::string interval() const;
  // "a number in [0, 100]", "a whole number in [0, 4294967296]".
  std::string text() const;
};

// Thresholds of a comparison: `shadeproof compare`'s options and the gate file's keys.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr NumberRange kColourThreshold{0, kInfinity};  // fail, warn, hardfail, …: inf never fails
inline constexpr NumberRange kPercentRange{0, 100};           // failpercent, warnpercent
// fail-ulp, warn-ulp: two float32 values are fewer than 2^32 ulps apart.
inline constexpr NumberRange kUlpRange{0, 4294967296.0, false, true};
// allow-failures, allow-coverage: at most every pixel of the largest image.
inline constexpr NumberRange kPixelCountRange{0, static_cast<double>(kMaxPixelsLimit), false, true};

}  // namespace shadeproof::model
