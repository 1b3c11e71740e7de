// The fast path against the reference renderer's raster visibility on every standard scene:
// coverage (which primitive covers which pixel) must match exactly; colours are reported.
// (The reference is linked by this test only; the fast library never links it.)
#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene_io.hpp"
#include "shadeproof/render/reference_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace shadeproof::fast {
namespace {

std::vector<std::string> standard_scenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(SHADEPROOF_SCENE_DIR)) {
    const auto name = e.path().filename().string();
    if (e.path().extension() == ".json" && name != "gate.json") out.push_back(e.path().stem());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// agreement_bounds.txt: scene, accurate bound, fast bound on the targets whose reciprocal
// (square root) estimates have 14 bits or that divide (AVX3, scalar), fast bound on those
// whose estimates have 12 (AVX2, SSE4, SSSE3).
struct Bounds {
  double accurate = -1, fast = -1, fast12 = -1;
};
Bounds bounds_for(const std::string& scene) {
  std::ifstream in(SHADEPROOF_BOUNDS_FILE);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    Bounds b;
    if (fields >> name >> b.accurate >> b.fast >> b.fast12 && name == scene) return b;
  }
  return {};
}

bool twelve_bit_estimates(const std::string& target_name) {
  return target_name == "AVX2" || target_name == "SSE4" || target_name == "SSSE3";
}

// The configurations measured: both modes on the dispatched target, and fast mode on AVX2
// when this CPU has it and dispatches to another (so that an AVX-512 machine holds the 12-bit
// estimates to their bounds too).
struct Configuration {
  Mode mode;
  Target target;
};
std::vector<Configuration> configurations() {
  std::vector<Configuration> out = {{Mode::accurate, Target::automatic},
                                    {Mode::fast, Target::automatic}};
  const auto targets = supported_targets();
  if (!targets.empty() && targets.front() != Target::avx2 &&
      std::find(targets.begin(), targets.end(), Target::avx2) != targets.end())
    out.push_back({Mode::fast, Target::avx2});
  return out;
}

class Agreement : public ::testing::TestWithParam<std::string> {};

TEST_P(Agreement, CoverageMatchesTheReferenceExactly) {
  const model::Scene scene =
      model::load_scene(std::string(SHADEPROOF_SCENE_DIR) + "/" + GetParam() + ".json");
  if (model::needs_raycast(scene)) {
    EXPECT_THROW(render(scene, Options{}), model::NotExpressible);
    return;
  }
  reference::RenderOptions ro;
  ro.precision_bits = 53;  // coverage comes from the snapped integers; double suffices here
  ro.visibility = reference::VisibilityRequest::raster;
  ro.threads = 2;
  const model::Image want = reference::render(scene, ro);
  // The float32-input floor: the reference on the scene's numbers rounded to float32.
  reference::RenderOptions floor_options = ro;
  floor_options.inputs_float32 = true;
  const model::Image floor = reference::render(scene, floor_options);
  double worst_by_mode[2] = {0, 0};  // accurate, fast
  for (const Configuration& c : configurations()) {
    const Mode mode = c.mode;
    Options o;
    o.mode = mode;
    o.target = c.target;
    o.threads = 2;
    Log log;
    const model::Image got = render(scene, o, &log);
    ASSERT_EQ(got.pixel_count(), want.pixel_count());
    std::size_t mismatches = 0;
    std::ostringstream first;
    double worst_rel = 0;
    // Per pixel and channel: the fast path's error e against the reference, against
    // 2·(the floor's error) + 4 ulp of the reference value; the worst excess ratio
    // e/(2·floor + 4 ulp) over the image (≤ 1 means within the intended bound).
    // At the worst pixel and channel, e and the floor in ulp of the reference value (a floor
    // of 0 ulp means e itself must stay within 4 ulp there).
    double worst_ratio = 0, worst_e_ulp = 0, worst_floor_ulp = 0;
    std::size_t worst_pixel = 0;
    for (std::size_t i = 0; i < want.pixel_count(); ++i) {
      if (got.id[i] != want.id[i]) {
        if (++mismatches <= 10)
          first << " (" << i % want.width << ", " << i / want.width << "): fast id "
                << got.id[i] << ", reference id " << want.id[i] << "\n";
        continue;
      }
      if (want.id[i] == 0) continue;
      for (auto ch : {&model::Image::r, &model::Image::g, &model::Image::b}) {
        const double a = (got.*ch)[i], b = (want.*ch)[i];
        worst_rel = std::max(worst_rel, std::abs(a - b) / std::max(std::abs(b), 1.0 / 1024));
        const double floor_error = std::abs(static_cast<double>((floor.*ch)[i]) - b);
        const float fb = static_cast<float>(b);
        const double ulp = std::nextafter(std::abs(fb), INFINITY) - std::abs(fb);
        const double ratio = std::abs(a - b) / (2 * floor_error + 4 * ulp);
        if (ratio > worst_ratio) {
          worst_ratio = ratio;
          worst_pixel = i;
          worst_e_ulp = std::abs(a - b) / ulp;
          worst_floor_ulp = floor_error / ulp;
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << GetParam() << ", mode " << int(mode) << ":\n" << first.str();
    const bool fast12 = mode == Mode::fast && twelve_bit_estimates(log.target);
    const std::string m = mode == Mode::accurate ? "accurate" : fast12 ? "fast12" : "fast";
    RecordProperty("worst_relative_" + m, std::to_string(worst_rel));
    RecordProperty("worst_floor_ratio_" + m, std::to_string(worst_ratio));
    std::printf("%-28s %-8s worst relative %.3g, worst e/(2 floor + 4 ulp) %.3g at (%zu, %zu)"
                " (e %.3g ulp, floor %.3g ulp)\n",
                GetParam().c_str(), m.c_str(), worst_rel, worst_ratio,
                worst_pixel % want.width, worst_pixel / want.width, worst_e_ulp, worst_floor_ulp);
    if (c.target == Target::automatic) worst_by_mode[mode == Mode::accurate ? 0 : 1] = worst_ratio;
    const Bounds b = bounds_for(GetParam());
    const double bound = mode == Mode::accurate ? b.accurate : fast12 ? b.fast12 : b.fast;
    ASSERT_GE(bound, 0) << GetParam() << " has no line in " << SHADEPROOF_BOUNDS_FILE;
    EXPECT_LE(worst_ratio, bound) << GetParam() << ", mode " << m << ", worst at ("
                                  << worst_pixel % want.width << ", "
                                  << worst_pixel / want.width << ")";
  }
  // The accurate mode's stable formulations must not lose to the cheap ones anywhere.
  EXPECT_LE(worst_by_mode[0], worst_by_mode[1])
      << GetParam() << ": accurate is worse than fast against the float32-input floor";
}

INSTANTIATE_TEST_SUITE_P(StandardScenes, Agreement, ::testing::ValuesIn(standard_scenes()),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace shadeproof::fast
