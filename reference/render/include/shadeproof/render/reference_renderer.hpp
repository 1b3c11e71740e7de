// The reference renderer: every pixel shaded with the lecture's formulas at a chosen
// precision, rounded to float32 only when stored. docs/conventions.md is its specification.
#pragma once

#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shadeproof::reference {

enum class VisibilityRequest { automatic, raster, raycast };

struct RenderOptions {
  // Significand bits of the scalar type: 24 float, 53 double, 64 long double, 113 float128,
  // anything else (≥ 16) MPFR at that many bits.
  int precision_bits = 113;
  VisibilityRequest visibility = VisibilityRequest::automatic;
  bool inputs_float32 = false;  // round every scene number to float32 first
  bool certify = false;         // re-evaluate a pixel sample at twice the precision
  int certify_samples = 1024;
  int threads = 0;              // 0: all hardware threads
  // Called now and then from the calling thread with the fraction done, in [0, 1].
  std::function<void(double)> progress;
};

struct RenderLog {
  model::Visibility visibility = model::Visibility::raster;
  std::string scalar;            // "float128", "mpfr", …
  int precision_bits = 0;        // actual significand bits used
  std::uint64_t triangles = 0;
  std::uint64_t zero_area_triangles = 0;  // skipped (after snapping, or degenerate)
  std::uint64_t culled_triangles = 0;
  std::uint64_t clipped_triangles = 0;    // crossing the near plane
  std::uint64_t dropped_triangles = 0;    // entirely behind the near plane or off the guard band
  std::uint64_t covered_pixels = 0;
  std::uint64_t nonfinite_pixels = 0;     // NaN or Inf produced in a covered pixel
  // Pixels whose colour used a checker texture at a point within 1e-7 (relative to the point's
  // size) of a cell boundary: another renderer's cell may differ there
  // (reference/render/src/texture.hpp).
  // Flat and Gouraud faces count once per face or vertex evaluation, not per pixel.
  std::uint64_t texture_boundary_pixels = 0;
  // --certify
  std::uint64_t certified_pixels = 0;
  std::uint64_t certify_mismatches = 0;   // float32 values that differ at twice the precision
  int certify_min_agreeing_bits = 0;      // fewest bits agreeing between p and 2p, over the sample
  double seconds = 0.0;
  std::vector<std::string> notes;         // terms left out, modes ignored, …
};

// Renders the scene. Deterministic: the pixel data do not depend on the thread count.
// Never throws for a valid scene; throws model::NotExpressible for options the scene
// cannot honour (e.g. raster visibility for a scene with analytic spheres).
model::Image render(const model::Scene& scene, const RenderOptions& options,
                    RenderLog* log = nullptr);

}  // namespace shadeproof::reference
