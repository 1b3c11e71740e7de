// Shared by the povray tests: the skip when POV-Ray is missing, and a renderer of hand-written
// SDL with the exact settings the backend uses.
#pragma once

#include "shadeproof/povray/povray_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace shadeproof::povray::test {

// "unavailable", never a silent pass.
#define SHADEPROOF_REQUIRE_POVRAY()                                              \
  do {                                                                           \
    std::string why_unavailable;                                                 \
    if (!::shadeproof::povray::available({}, &why_unavailable))                  \
      GTEST_SKIP() << "povray unavailable: " << why_unavailable;                 \
  } while (0)

// 16-bit output: POV-Ray rounds to the nearest of v/65535, so a correct value is within half a
// step (7.63e-6) of the exact one; its float32 colour arithmetic adds ~1e-6 relative (values
// here ≤ 1, so 1e-6 absolute). A formula off by one step or more fails.
constexpr double kHalfStep = 0.5 / 65535.0;
constexpr double kTolerance = kHalfStep + 1e-6;

// The camera line for eye (0,0,5) looking at the origin, vertical field of view fov_y.
inline std::string camera_sdl(double fov_y_deg, int width, int height) {
  const double t = std::tan(fov_y_deg * std::numbers::pi / 360.0);
  char buffer[400];
  std::snprintf(buffer, sizeof buffer,
                "camera { perspective location <0,0,5> right <%.17g,0,0> up <0,1,0> "
                "direction <0,0,%.17g> sky <0,1,0> look_at <0,0,0> }\n",
                -static_cast<double>(width) / height, 1.0 / (2.0 * t));
  return buffer;
}

inline std::string header_sdl(const std::string& ambient_light = "<0,0,0>", int max_trace = 5) {
  return "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb " + ambient_light +
         " max_trace_level " + std::to_string(max_trace) + " adc_bailout 0 }\n";
}

}  // namespace shadeproof::povray::test
