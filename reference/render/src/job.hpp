// What one render pass at one scalar type is asked to do, and what it counts.
#pragma once

#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace shadeproof::reference {

struct Job {
  int bits = 113;
  int threads = 0;
  model::Visibility visibility = model::Visibility::raster;
  std::function<void(double)> progress;  // called from the calling thread
  double progress_from = 0.0, progress_to = 1.0;
  // When set, only the pixels with a nonzero entry are evaluated (the certify sample); the
  // others keep the background.
  const std::vector<std::uint8_t>* mask = nullptr;
};

struct JobCounts {
  int precision_bits = 0;  // actual significand bits of the scalar
  std::uint64_t triangles = 0, zero_area = 0, culled = 0, clipped = 0, dropped = 0;
  std::uint64_t covered = 0, nonfinite = 0;
  std::uint64_t texture_boundary = 0;  // pixels shaded with a texture point near a cell boundary
};

// Renders `scene` at the scalar S (instantiated for float, double, long double, float128 and
// mpfr_float in render_at_*.cpp). The caller holds the precision guard for S.
template <class S>
model::Image render_at(const model::Scene& scene, const Job& job, JobCounts& counts);

}  // namespace shadeproof::reference
