// The floor ratio of a pair (floor_ratio.hpp). The comparison library measures absolute,
// relative and ulp differences of two images; this is the harness's only figure of three.
#include "shadeproof/harness/floor_ratio.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace shadeproof::harness {
namespace {

// The spacing of float32 at |t|: 2^-149 at 0, inf at FLT_MAX (then nothing can fail).
double ulp32(float t) {
  const float m = std::abs(t);
  return static_cast<double>(std::nextafter(m, std::numeric_limits<float>::infinity())) -
         static_cast<double>(m);
}

// r = e / (k·f + u·ulp): 0 when e = 0, +inf when a value is not a number or a lone infinity.
double channel_ratio(float a, float t, float floor, double k, double u) {
  if (std::isnan(a) || std::isnan(t)) return std::numeric_limits<double>::infinity();
  if (a == t) return 0.0;  // also the same infinity
  if (std::isinf(a) || std::isinf(t)) return std::numeric_limits<double>::infinity();
  const double e = std::abs(static_cast<double>(a) - static_cast<double>(t));
  // A non-finite floor (the rounded inputs overflowed) bounds nothing: f = inf, r = 0.
  const double f = std::abs(static_cast<double>(floor) - static_cast<double>(t));
  return e / (k * f + u * ulp32(t));
}

}  // namespace

FloorRatio floor_ratio(const model::Image& truth, const model::Image& a,
                       const model::Image& floor, double k, double u, double max_ratio) {
  FloorRatio out;
  const std::array<const model::Channel<float>*, 3> plane_t = {&truth.r, &truth.g, &truth.b};
  const std::array<const model::Channel<float>*, 3> plane_a = {&a.r, &a.g, &a.b};
  const std::array<const model::Channel<float>*, 3> plane_f = {&floor.r, &floor.g, &floor.b};
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      const std::size_t i = truth.index(x, y);
      if (!(truth.coverage[i] > 0.0f && a.coverage[i] > 0.0f && truth.id[i] == a.id[i])) continue;
      ++out.compared_pixels;
      bool over = false;
      for (std::size_t c = 0; c < 3; ++c) {
        const float vt = (*plane_t[c])[i], va = (*plane_a[c])[i], vf = (*plane_f[c])[i];
        const double r = channel_ratio(va, vt, vf, k, u);
        over = over || !(r <= max_ratio);
        if (out.x < 0 || r > out.max) {  // strictly: the first worst in scan order
          out.max = r;
          out.x = x;
          out.y = y;
          out.channel = static_cast<int>(c);
          out.a = va;
          out.truth = vt;
          out.floor = vf;
        }
      }
      out.over_pixels += over ? 1 : 0;
    }
  }
  return out;
}

}  // namespace shadeproof::harness
