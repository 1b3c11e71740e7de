// Number formatting shared by the comparison's messages and summaries.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace shadeproof::compare {

// printf's %g (6 significant digits, as idiff prints its figures); "inf", "nan" spelled so.
inline std::string g(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// A float with the 9 significant digits that identify it exactly.
inline std::string float_text(float value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));
  return text;
}

inline std::string count_text(std::uint64_t n) { return std::to_string(n); }

}  // namespace shadeproof::compare
