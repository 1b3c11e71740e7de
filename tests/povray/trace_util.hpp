// Closed-form ray geometry shared by the traced-facts tests: the camera's pixel-centre rays,
// Snell's refraction, and vectors written as SDL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

namespace shadeproof::povray::test {

using V3 = Eigen::Vector3d;

inline std::string vec(const V3& v) {
  char buffer[120];
  std::snprintf(buffer, sizeof buffer, "<%.17g,%.17g,%.17g>", v.x(), v.y(), v.z());
  return buffer;
}

// Centre-of-pixel ray direction (unnormalised) of camera_sdl(fov, w, h) at eye (0,0,5).
inline V3 ray(int i, int j, int w, int h, double fov) {
  const double t = std::tan(fov * std::numbers::pi / 360.0);
  return {(2 * (i + 0.5) / w - 1) * t * w / h, (1 - 2 * (j + 0.5) / h) * t, -1};
}

// Snell: T = d/η + (cos θi/η − √k)·n, or none at total internal reflection (k < 0).
inline std::optional<V3> refract(const V3& d, const V3& n, double eta) {
  const double cos_i = -d.dot(n);
  const double k = 1 - (1 - cos_i * cos_i) / (eta * eta);
  if (k < 0) return std::nullopt;
  return V3(d / eta + (cos_i / eta - std::sqrt(k)) * n);
}

}  // namespace shadeproof::povray::test
