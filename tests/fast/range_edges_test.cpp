// The fast path at the edges of the scene format's documented ranges (docs/robustness.md,
// "Numbers and ranges"): shininess 1e6, roughness 0.001, ior 0.01 and 100, attenuation
// coefficients 1e-9 and 1e9, colours, intensities and weights 1e6 (all at once too), on
// every target in both modes, renders finite colours only.
// Beyond these edges the loader refuses the scene (tests/model/scene_refusal_test.cpp): at
// 1e308, 1e-300 and 1e-308 the float32 arithmetic wrote NaN where the reference wrote
// numbers.
#include "test_scenes.hpp"

#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace shadeproof::fast::testing {
namespace {

using nlohmann::json;

json edge_scene(const json& material, const json& attenuation) {
  json scene = json::parse(R"({
    "camera": {"eye": [0, 0.5, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
               "width": 40, "height": 40},
    "ambient": [0.1, 0.1, 0.1], "viewer": "local", "environment": {"type": "sky"},
    "lights": [{"type": "point", "position": [1, 2, 2]},
               {"type": "directional", "direction": [-1, -1, -1]}],
    "materials": {"m": {"diffuse": [0.8, 0.8, 0.8], "specular": [0.5, 0.5, 0.5],
                        "ambient": [0.2, 0.2, 0.2], "reflect": 0.2}},
    "objects": [{"shape": {"type": "uv_sphere"}, "material": "m", "normals": "analytic"},
                {"shape": {"type": "plane", "size": [4, 4]}, "material": "m",
                 "shading": "gouraud", "transform": {"translate": [0, -1, 0]}}]})");
  scene["materials"]["m"].update(material);
  scene["lights"][0]["attenuation"] = attenuation;
  if (material.contains("emission")) {  // the brightest lights and environment too
    for (json& light : scene["lights"]) {
      light["color"] = {1e6, 1e6, 1e6};
      for (const char* k : {"ambient_intensity", "diffuse_intensity", "specular_intensity"})
        light[k] = 1e6;
    }
    scene["ambient"] = {1e6, 1e6, 1e6};
    scene["environment"] = {{"type", "sky"}, {"zenith", {1e6, 1e6, 1e6}}, {"horizon", {1e6, 1e6, 1e6}},
                            {"ground", {1e6, 1e6, 1e6}}, {"checker", {1e6, 1e6, 1e6}}};
  }
  return scene;
}

struct Edge {
  const char* name;
  json material;
  json attenuation = "none";
};

std::vector<Edge> edges() {
  const json ct = {{"specular_model", "cook_torrance"}};
  auto with = [](json base, const json& more) {
    base.update(more);
    return base;
  };
  return {
      {"shininess_max_phong", {{"shininess", 1e6}, {"specular_model", "phong"}}},
      {"shininess_max_blinn", {{"shininess", 1e6}}},
      {"roughness_min_beckmann", with(ct, {{"cook_torrance", {{"roughness", 1e-3}}}})},
      {"roughness_min_ggx_exact",
       with(ct, {{"cook_torrance", {{"roughness", 1e-3}, {"distribution", "ggx"}, {"fresnel", "exact"}}}})},
      {"ior_min", with(ct, {{"cook_torrance", {{"ior", 0.01}, {"fresnel", "exact"}}}, {"refract", 0.3}, {"ior", 0.01}})},
      {"ior_max", with(ct, {{"cook_torrance", {{"ior", 100}, {"fresnel", "exact"}}}, {"refract", 0.3}, {"ior", 100}})},
      {"k0_min", json::object(), {{"k0", 1e-9}}},
      {"k_max", json::object(), {{"k0", 1e9}, {"k1", 1e9}, {"k2", 1e9}}},
      {"k2_min", json::object(), {{"k0", 0}, {"k2", 1e-9}}},
      // Every factor at its largest at once: colours, weights and the attenuation 1/k0.
      {"everything_at_once",
       with(ct, {{"ambient", {1e6, 1e6, 1e6}}, {"diffuse", {1e6, 1e6, 1e6}},
                 {"specular", {1e6, 1e6, 1e6}}, {"emission", {1e6, 1e6, 1e6}}, {"reflect", 1e6},
                 {"refract", 1e6}, {"ior", 100},
                 {"cook_torrance", {{"roughness", 1e-3}, {"distribution", "ggx"}, {"fresnel", "exact"}}}}),
       {{"k0", 1e-9}}},
  };
}

class RangeEdges : public TargetTest {};

TEST_P(RangeEdges, RenderFiniteColours) {
  for (const Edge& edge : edges()) {
    SCOPED_TRACE(edge.name);
    const model::Scene scene =
        model::parse_scene(edge_scene(edge.material, edge.attenuation).dump(), edge.name, ".");
    for (const Mode mode : {Mode::accurate, Mode::fast}) {
      const model::Image image = render(scene, options(mode));
      for (std::size_t i = 0; i < image.pixel_count(); ++i)
        ASSERT_TRUE(std::isfinite(image.r[i]) && std::isfinite(image.g[i]) && std::isfinite(image.b[i]))
            << (mode == Mode::fast ? "fast" : "accurate") << ", pixel " << i;
    }
  }
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(RangeEdges);

}  // namespace
}  // namespace shadeproof::fast::testing
