// POV-Ray 3.7's weight of a totally internally reflected ray (docs/povray.md), verified by a
// render of a glass wedge of hand-written SDL against the closed form computed here.
//
// A pigment with transmit t < 1 weighs every refracted ray by t. When the refraction is
// impossible (total internal reflection) the reflected ray that replaces it is weighted by 1,
// not t: the colour of a path through the wedge is t^(refractions) · sky(d), however many
// total internal reflections it makes. Our lighting equation writes refract·trace(T_v) with
// T_v := R_v at TIR, so each TIR costs the weight t once more (docs/conventions.md).
#include "povray_test_util.hpp"
#include "trace_util.hpp"

#include <Eigen/Core>

#include <limits>
#include <optional>

namespace shadeproof::povray::test {
namespace {


TEST(PovrayTirFacts, TotalInternalReflectionIsWeightedOneNotTheTransmit) {
  SHADEPROOF_REQUIRE_POVRAY();
  const double eta = 1.5, alpha = 35 * std::numbers::pi / 180, t = 0.5;
  const V3 bottom(std::sin(alpha), 0, -std::cos(alpha));  // outward, through (0,0,−1)
  const double offset = bottom.dot(V3(0, 0, -1));
  const int w = 16, h = 1;
  const double fov = 20.0;  // vertical: ±70° horizontally at aspect 16, enough for TIR
  const std::string sdl =
      header_sdl("<1,1,1>", 10) + camera_sdl(fov, w, h) +
      wedge_under_direction_sky_sdl(bottom, offset, t);
  const auto image = run_sdl(sdl, w, h, OutputFormat::png16, Options{});
  int tir_pixels = 0;
  double worst_ours = 0;  // how far our refract·trace(R_v) weighting would be at TIR pixels
  for (int i = 0; i < w; ++i) {
    V3 d = ray(i, 0, w, h, fov).normalized();
    V3 p = V3(0, 0, 5) + (5 / -d.z()) * d;
    int refractions = 0, reflections = 0;
    if (bottom.dot(p) <= offset) {  // rays beyond the apex line miss the wedge
      d = *refract(d, V3(0, 0, 1), eta);
      ++refractions;
      for (int bounce = 0; bounce < 8; ++bounce) {
        const double inf = std::numeric_limits<double>::infinity();
        const double s_top = d.z() > 0 ? -p.z() / d.z() : inf;
        const double den = bottom.dot(d);
        const double s_bottom = den > 0 ? (offset - bottom.dot(p)) / den : inf;
        if (std::isinf(s_top) && std::isinf(s_bottom)) break;  // out the wedge's open end
        const V3 n = s_top < s_bottom ? V3(0, 0, 1) : bottom;
        p += std::min(s_top, s_bottom) * d;
        if (auto out = refract(d, -n, 1 / eta)) {
          d = *out;
          ++refractions;
          break;
        }
        d -= 2 * d.dot(n) * n;  // total internal reflection
        ++reflections;
      }
    }
    tir_pixels += reflections > 0;
    const double pov_weight = std::pow(t, refractions);
    const double our_weight = std::pow(t, refractions + reflections);
    const std::size_t k = image.index(i, 0);
    const double sky[3] = {0.5 + 0.5 * d.x(), 0.5 + 0.5 * d.y(), 0.5 + 0.5 * d.z()};
    const double got[3] = {image.r[k], image.g[k], image.b[k]};
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got[c], pov_weight * sky[c], kTolerance) << "pixel " << i << " channel " << c;
      worst_ours = std::max(worst_ours, std::abs(got[c] - our_weight * sky[c]));
    }
  }
  EXPECT_GT(tir_pixels, 3);                  // the wedge does reflect totally
  EXPECT_GT(worst_ours, 1000 * kTolerance);  // and there the two weightings differ
}

}  // namespace
}  // namespace shadeproof::povray::test
