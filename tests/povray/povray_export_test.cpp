// The exporter's SDL for a tiny scene, written out by hand, and the safety of its text.
#include "scene_fixture.hpp"
#include "shadeproof/povray/povray_backend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace shadeproof::povray::test {
namespace {

// The camera's direction length 1/(2·tan(fov_y/2)) at 90°, as %.17g: tan(π/4) rounds to just
// below 1 in double, so this is not exactly 0.5; computed here from the formula.
std::string direction_length_90() {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", 1.0 / (2.0 * std::tan(90 * (std::numbers::pi / 180.0) / 2)));
  return buffer;
}

TEST(PovrayExport, TinySceneGolden) {
  // Derivation: light 1/(1 + 0.5·d) = ½ · 2/(1 + d/2): fade_distance 2, fade_power 1, colour
  // ½·Id. Material Kd = (0.5, 0.25, 0): diffuse 0.5, pigment (1, 0.5, 0); ambient Ka/pigment
  // = (0.25, 1, 0) (blue: Ka = 0); Ks⊗Is = 0.5·Id: specular 0.5; Blinn n = 4: roughness 0.25.
  const std::string expected =
      "// Exported by shadeproof (docs/povray.md): every value explicit.\n"
      "#version 3.7;\n"
      "global_settings {\n"
      "  assumed_gamma 1.0\n"
      "  ambient_light rgb <0.5, 0.5, 0.5>\n"
      "  max_trace_level 5\n"
      "  adc_bailout 0\n"
      "}\n"
      "camera {\n"
      "  perspective\n"
      "  location <0, 0, 5>\n"
      "  right <-2, 0, 0>\n"
      "  up <0, 1, 0>\n"
      "  direction <0, 0, " + direction_length_90() + ">\n"
      "  sky <0, 1, 0>\n"
      "  look_at <0, 0, 0>\n"
      "}\n"
      "background { rgbt <0, 0, 0, 1> }\n"
      "light_source {\n"
      "  <1, 2, 3>\n"
      "  color rgb <0.5, 0.5, 0.5>\n"
      "  fade_distance 2\n"
      "  fade_power 1\n"
      "}\n"
      "mesh2 {\n"
      "  vertex_vectors {\n"
      "    3,\n"
      "    <0, 0, 0>,\n"
      "    <1, 0, 0>,\n"
      "    <0, 1, 0>\n"
      "  }\n"
      "  face_indices {\n"
      "    1,\n"
      "    <0, 1, 2>\n"
      "  }\n"
      "  texture {\n"
      "    pigment { rgbt <1, 0.5, 0, 0> }\n"
      "    finish {\n"
      "      ambient rgb <0.25, 1, 0>\n"
      "      emission rgb <0, 0, 0>\n"
      "      diffuse 0.5\n"
      "      brilliance 1\n"
      "      crand 0\n"
      "      phong 0\n"
      "      phong_size 1\n"
      "      specular 0.5\n"
      "      roughness 0.25\n"
      "      metallic 0\n"
      "      reflection rgb <0, 0, 0>\n"
      "    }\n"
      "  }\n"
      "  no_shadow\n"
      "}\n";
  EXPECT_EQ(export_sdl(tiny_scene()), expected);
}

TEST(PovrayExport, NumbersRoundTrip) {
  auto scene = tiny_scene();
  scene.objects[0].mesh.positions[1] = {0.1, 1.0 / 3.0, -2.5e-17};
  const std::string sdl = export_sdl(scene);
  EXPECT_NE(sdl.find("<0.10000000000000001, 0.33333333333333331, -2.4999999999999999e-17>"),
            std::string::npos);
}

TEST(PovrayExport, NoSceneTextReachesTheSdl) {
  auto scene = tiny_scene();
  scene.name = "#include \"/etc/passwd\"";
  scene.materials[0].name = "#fopen F \"x\" write";
  scene.objects[0].name = "}\n#declare X = 1;";
  scene.objects[0].source = "obj:#include.obj";
  const std::string sdl = export_sdl(scene);
  EXPECT_EQ(std::count(sdl.begin(), sdl.end(), '#'), 1);  // #version alone
  EXPECT_EQ(sdl.find("passwd"), std::string::npos);
  EXPECT_EQ(sdl.find("fopen"), std::string::npos);
  EXPECT_EQ(sdl.find("declare"), std::string::npos);
}

TEST(PovrayExport, SmoothMeshWritesOneNormalPerCorner) {
  auto scene = tiny_scene();
  auto& mesh = scene.objects[0].mesh;
  mesh.file_normals = {{0, 0, 2}, {0, 0.6, 0.8}, {0.6, 0, 0.8}};
  scene.objects[0].normals = model::NormalSource::file;
  const std::string sdl = export_sdl(scene);
  // Normalised (2 → 1), then listed per corner and indexed 0, 1, 2.
  EXPECT_NE(sdl.find("  normal_vectors {\n    3,\n    <0, 0, 1>,\n    <0, 0.59999999999999998, "
                     "0.80000000000000004>,\n    <0.59999999999999998, 0, 0.80000000000000004>\n"
                     "  }\n"),
            std::string::npos)
      << sdl;
  EXPECT_NE(sdl.find("  normal_indices {\n    1,\n    <0, 1, 2>\n  }\n"), std::string::npos);
}

TEST(PovrayExport, DirectionalLightIsParallelWithPointAt) {
  auto scene = tiny_scene();
  scene.lights[0].type = model::LightType::directional;
  scene.lights[0].direction = {0, -1, 0};
  scene.lights[0].attenuation = {};
  const std::string sdl = export_sdl(scene);
  EXPECT_NE(sdl.find("light_source {\n  <0, 1, 0>\n  color rgb <1, 1, 1>\n  parallel\n"
                     "  point_at <0, 0, 0>\n}\n"),
            std::string::npos)
      << sdl;
}

}  // namespace
}  // namespace shadeproof::povray::test
