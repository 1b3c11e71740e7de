// Closed-form ray geometry shared by the traced-facts tests: the camera's pixel-centre rays,
// Snell's refraction, numbers and vectors written as SDL, and their glass-wedge scene.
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

inline std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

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

// A glass wedge (ior 1.5, pigment transmit `transmit`, no lighting terms) between the plane
// z = 0 and the plane bottom·p = offset, under a sky that shows a direction d as ½ + d/2 in
// RGB (each colour map ×3: the average of the three pigments divides by 3), as SDL.
inline std::string wedge_under_direction_sky_sdl(const V3& bottom, double offset,
                                                 double transmit) {
  return "sky_sphere { pigment { average pigment_map {\n"
         " [1 function { x*0.5+0.5 } color_map { [0 rgb 0] [1 rgb <3,0,0>] }]\n"
         " [1 function { y*0.5+0.5 } color_map { [0 rgb 0] [1 rgb <0,3,0>] }]\n"
         " [1 function { z*0.5+0.5 } color_map { [0 rgb 0] [1 rgb <0,0,3>] }] } } }\n"
         "intersection { plane { <0,0,1>, 0 } plane { " + vec(bottom) + ", " + number(offset) +
         " }\n no_shadow texture { pigment { rgbt <1,1,1," + number(transmit) + "> } "
         "finish { ambient 0 emission 0 diffuse 0 phong 0 specular 0 reflection 0 } }\n"
         " interior { ior 1.5 } }\n";
}

}  // namespace shadeproof::povray::test
