// POV-Ray's image is linear in the quantities of light (docs/povray.md, "Exposures"): the fact
// render()'s exposures rest on, and render() reading every value at its own 16-bit step.
#include "povray_test_util.hpp"
#include "shadeproof/model/scene_io.hpp"
#include "shadeproof/povray/povray_backend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace shadeproof::povray::test {
namespace {

model::Scene suite_scene(const std::string& file, int size) {
  model::Scene scene = model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/" + file);
  scene.camera.width = size;
  scene.camera.height = size;
  return scene;
}

std::string with_bailout(std::string sdl, const std::string& bailout) {
  const std::string ours = "adc_bailout 0\n";
  const auto at = sdl.find(ours);
  EXPECT_NE(at, std::string::npos) << "the exporter's adc_bailout line moved";
  if (at != std::string::npos) sdl.replace(at, ours.size(), "adc_bailout " + bailout + "\n");
  return sdl;
}

float largest_covered(const model::Image& image) {
  float top = 0;
  for (std::size_t k = 0; k < image.pixel_count(); ++k) {
    if (image.coverage[k] == 0.0f) continue;
    top = std::max({top, image.r[k], image.g[k], image.b[k]});
  }
  return top;
}

// The image at exposure 2^-(base + j), times 2^j, against the image at 2^-base: if POV-Ray is
// linear in the light, the two 16-bit roundings alone separate them, half a step of each:
// (2^j/2 + 1/2)/65535, with no allowance for arithmetic (a power of two scales every float
// operation exactly). Returns the worst excess over that bound (≤ 0 when linear) and counts
// the values compared that are not tiny, so that the check is not vacuous.
struct Linearity {
  double worst_excess = -1;
  int values = 0, bright_values = 0;
};

Linearity compare_exposures(const model::Image& base, const model::Image& lower, int j) {
  Linearity out;
  const double scale = std::ldexp(1.0, j);
  const double bound = (0.5 * scale + 0.5) / 65535.0;
  const std::array<const model::Channel<float>*, 3> a = {&base.r, &base.g, &base.b};
  const std::array<const model::Channel<float>*, 3> b = {&lower.r, &lower.g, &lower.b};
  for (std::size_t k = 0; k < base.pixel_count(); ++k) {
    if (base.coverage[k] == 0.0f) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const double v0 = (*a[c])[k], vj = static_cast<double>((*b[c])[k]) * scale;
      out.worst_excess = std::max(out.worst_excess, std::abs(vj - v0) - bound);
      ++out.values;
      out.bright_values += v0 > 0.01;  // 655 steps and more
    }
  }
  return out;
}

// Traced reflection and refraction (their weights are material constants), an environment
// seen in a mirror, emission and per-light colours; with our adc_bailout 0 and with POV-Ray's
// default 1/255 and a coarse 0.05 (the bailout compares a ray's weight, never its light).
TEST(PovrayExposureFacts, ImageIsLinearInEveryQuantityOfLight) {
  SHADEPROOF_REQUIRE_POVRAY();
  for (const char* file : {"traced_mirror_glass.json", "environment_reflect.json",
                           "coloured_lights_emission.json"}) {
    const model::Scene scene = suite_scene(file, 20);
    const int w = scene.camera.width, h = scene.camera.height;
    // The base exposure: the first at which nothing covered reaches 0.9 (no value clips).
    int base = 0;
    model::Image at_base;
    for (;; ++base) {
      ASSERT_LT(base, 12) << file << ": values beyond 2^12";
      at_base = run_sdl(export_sdl(at_exposure(scene, base)), w, h, OutputFormat::png16, {});
      if (largest_covered(at_base) < 0.9f) break;
    }
    for (const char* bailout : {"0", "1/255", "0.05"}) {
      const std::string base_sdl = with_bailout(export_sdl(at_exposure(scene, base)), bailout);
      const model::Image reference = run_sdl(base_sdl, w, h, OutputFormat::png16, {});
      for (const int j : {1, 3}) {
        const std::string sdl = with_bailout(export_sdl(at_exposure(scene, base + j)), bailout);
        const model::Image lower = run_sdl(sdl, w, h, OutputFormat::png16, {});
        const Linearity l = compare_exposures(reference, lower, j);
        EXPECT_LE(l.worst_excess, 0.0)
            << file << ", adc_bailout " << bailout << ", 2^-" << base << " against 2^-"
            << base + j << ": not linear beyond the two roundings";
        EXPECT_GT(l.bright_values, 50) << file << ": too few values above 0.01 to tell";
        EXPECT_EQ(l.values, 3 * static_cast<int>(std::count_if(
                                    reference.coverage.begin(), reference.coverage.end(),
                                    [](float a) { return a != 0.0f; })));
      }
    }
  }
}

// render() on a scene whose values reach past 1 (coloured_lights_emission ×4): every value below 1 at some exposure 2^-k is
// read there, its step 2^k/65535 (nothing comes from the half-float EXR), and a value in
// [2^(k-1), 2^k) has the step of exposure 2^-k: the finest POV-Ray's PNG gives it.
TEST(PovrayExposureFacts, RenderReadsEveryValueAtItsOwnExposure) {
  SHADEPROOF_REQUIRE_POVRAY();
  // At exposure 2^2 (every quantity of light ×4, exact) its values reach past 1.
  const model::Scene scene = at_exposure(suite_scene("coloured_lights_emission.json", 20), -2);
  Log log;
  const model::Image image = render(scene, Options{}, &log);
  ASSERT_TRUE(image.has_step());
  const int exposures = std::stoi(image.metadata.at("shadeproof:povray_exposures"));
  EXPECT_GE(exposures, 2) << "the scene's values should reach past 1";
  EXPECT_EQ(image.metadata.count("shadeproof:povray_exr_values"), 0u);
  EXPECT_EQ(image.metadata.at("shadeproof:povray_format"), "png16-exposures");
  const std::array<const model::Channel<float>*, 3> v = {&image.r, &image.g, &image.b};
  int above_one = 0;
  for (std::size_t k = 0; k < image.pixel_count(); ++k) {
    if (image.coverage[k] == 0.0f) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const double value = (*v[c])[k], step = image.step[c][k];
      // step = 2^k/65535 for an exposure k in [0, exposures).
      const double k_exact = std::log2(step * 65535.0);
      ASSERT_NEAR(k_exact, std::round(k_exact), 1e-6) << "pixel " << k;
      const int e = static_cast<int>(std::round(k_exact));
      ASSERT_GE(e, 0);
      ASSERT_LT(e, exposures);
      // Below 1 at its exposure, and clipped at the one before (≥ 65534.5/65535 there, read
      // as the largest code, so at least 2^(e-1)·65534/65535 here).
      EXPECT_LE(value, std::ldexp(65534.0 / 65535.0, e) * (1 + 1e-7)) << "pixel " << k;
      if (e > 0) {
        EXPECT_GE(value, std::ldexp(65534.0 / 65535.0, e - 1) * (1 - 1e-7));
      }
      above_one += value > 1;
    }
  }
  EXPECT_GT(above_one, 0);
}

}  // namespace
}  // namespace shadeproof::povray::test
