// Uses an installed shadeproof: the lecture's Blinn specular at 256 bits against a naive float
// implementation of it from the same float inputs, and a scene rendered by the reference twice
// (at 53 and 113 bits) and compared. Prints what it finds; exit 0 when all of it ran.
#include <shadeproof/compare/comparison.hpp>
#include <shadeproof/formulas/formulas.hpp>
#include <shadeproof/model/scene_io.hpp>
#include <shadeproof/render/reference_renderer.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sp = shadeproof;
namespace f = shadeproof::formulas;

// A float implementation as one might write it: powf of an unnormalised dot product.
float naive_blinn(const float* n, const float* h, float shininess) {
  return std::pow(std::max(n[0] * h[0] + n[1] * h[1] + n[2] * h[2], 0.0f), shininess);
}

const char* kScene = R"({
  "name": "consumer",
  "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
             "width": 32, "height": 32, "near": 0.1, "far": 100},
  "ambient": [0.1, 0.1, 0.1],
  "lights": [{"type": "point", "position": [2, 3, 4], "diffuse": [1, 1, 1],
              "specular": [1, 1, 1], "attenuation": "none"}],
  "materials": {"plastic": {"ambient": [0.2, 0.3, 0.6], "diffuse": [0.2, 0.4, 0.8],
                            "specular": [0.6, 0.6, 0.6], "shininess": 32,
                            "specular_model": "blinn"}},
  "objects": [{"name": "ball", "shape": {"type": "uv_sphere", "radius": 1, "stacks": 12,
               "slices": 24}, "material": "plastic", "shading": "phong",
               "normals": "vertex"}]
})";

int main() {
  // N·H near 1 with n = 10⁴ (a stiff case of `shadeproof formulas`): the float dot product's
  // rounding, ~1e-7 relative, is amplified n times by the power.
  const float n[3] = {0.6f, 0.0f, 0.8f};
  const float h[3] = {0.6f, 0.0141f, 0.7999f};
  const float shininess = 10000.0f;
  const float mine = naive_blinn(n, h, shininess);
  double truth = 0;
  {
    const f::MpfrPrecision scope(256);
    using S = f::mpfr_float;
    const f::Vec3<S> N{S{n[0]}, S{n[1]}, S{n[2]}}, H{S{h[0]}, S{h[1]}, S{h[2]}};
    truth = static_cast<double>(f::blinn_specular(N, H, S{shininess}));
  }
  const float rounded = static_cast<float>(truth);
  const double ulp = std::nextafter(rounded, 1e30f) - rounded;
  std::printf("blinn_specular: naive float %.9g, truth %.17g, %.1f ulp apart\n",
              static_cast<double>(mine), truth, std::abs(mine - truth) / ulp);

  const sp::model::Scene scene = sp::model::parse_scene(kScene, "consumer.json", ".");
  sp::reference::RenderOptions options;
  options.precision_bits = 53;
  const sp::model::Image at53 = sp::reference::render(scene, options);
  options.precision_bits = 113;
  const sp::model::Image at113 = sp::reference::render(scene, options);
  sp::compare::Thresholds thresholds;
  thresholds.fail = 0;
  thresholds.fail_ulp = 1;
  const sp::compare::Comparison c = sp::compare::compare_images(at113, at53, thresholds);
  std::printf("reference at 53 bits against 113: %llu pixels compared, max %llu ulp, %s\n",
              static_cast<unsigned long long>(c.colour.compared_pixels),
              static_cast<unsigned long long>(c.colour.max_ulp),
              sp::compare::verdict_name(c.verdict));
  return c.colour.compared_pixels > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
