// The only ways text enters the SDL: numbers formatted here (round-trip %.17g, so POV-Ray
// parses the same double we hold) and fixed keywords. No string of the scene is written, so
// no directive (#include, #fopen, …) can come from a scene file.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace shadeproof::povray::detail {

// %.17g of a finite double ("0.10000000000000001", "1e-12", "-3"). A non-finite value has no
// SDL spelling: a logic error (the loader refuses them), so it throws.
inline std::string number(double v) {
  if (!std::isfinite(v)) throw std::logic_error("povray export: non-finite number");
  if (v == 0) return "0";  // also −0
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

inline std::string vector3(const Eigen::Vector3d& v) {
  return "<" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ">";
}

inline std::string integer(long long v) { return std::to_string(v); }

}  // namespace shadeproof::povray::detail
