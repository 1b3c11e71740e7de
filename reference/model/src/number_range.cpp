// NumberRange (number_range.hpp).
#include "shadeproof/model/number_range.hpp"

#include <cmath>
#include <cstdio>

namespace shadeproof::model {
namespace {

// 100, 0.001, 1e+06, inf: short, and exact for the bounds in use.
std::string bound_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const bool integral = std::abs(x) < 1e15 && x == std::floor(x);
  std::snprintf(buffer, sizeof buffer, integral ? "%.0f" : "%g", x);
  return buffer;
}

}  // namespace

bool NumberRange::contains(double x) const {
  if (std::isnan(x)) return false;
  if (whole && std::isfinite(x) && std::floor(x) != x) return false;
  if (whole && !std::isfinite(x)) return false;
  const bool above = lo_open ? x > lo : x >= lo;
  return above && x <= hi;
}

std::string NumberRange::interval() const {
  return std::string("in ") + (lo_open ? "(" : "[") + bound_text(lo) + ", " + bound_text(hi) +
         "]";
}

std::string NumberRange::text() const {
  return std::string(whole ? "a whole number " : "a number ") + interval();
}

}  // namespace shadeproof::model
