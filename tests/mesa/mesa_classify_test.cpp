// The Mesa backend's choice of program per object and its term classification.
#include "shadeproof/mesa/mesa_backend.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace shadeproof::mesa {
namespace {

model::Scene gouraud_scene() {
  return model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/gouraud_sphere.json");
}

Program program_of(const model::Scene& scene, const Options& options = {}) {
  return choose_programs(scene, options).at(0);
}

Fidelity fidelity_of(const model::Scene& scene, const std::string& prefix) {
  for (const TermClass& t : classify(scene))
    if (t.term.rfind(prefix, 0) == 0) return t.fidelity;
  ADD_FAILURE() << "no term starting with " << prefix;
  return Fidelity::exact;
}

TEST(MesaPrograms, FixedFunctionDrawsWhatOpenGLsLightingExpresses) {
  const model::Scene scene = gouraud_scene();
  ASSERT_EQ(scene.objects[0].shading, model::Shading::gouraud);
  EXPECT_EQ(program_of(scene), Program::fixed_function);
}

// Each change takes the Gouraud object out of fixed function's reach: GLSL lights it per
// vertex instead.
TEST(MesaPrograms, GouraudBeyondFixedFunctionIsLitPerVertexInGlsl) {
  const std::vector<std::pair<const char*, std::function<void(model::Scene&)>>> cases = {
      {"Phong specular", [](model::Scene& s) {
         s.materials[0].specular_model = model::SpecularModel::phong;
       }},
      {"shininess above 128", [](model::Scene& s) { s.materials[0].shininess = 200; }},
      {"clamped attenuation", [](model::Scene& s) {
         s.lights[0].attenuation = {model::AttenuationForm::polynomial, 1, 0.1, 0.01, true};
       }},
      {"screen interpolation", [](model::Scene& s) {
         s.objects[0].interpolation = model::Interpolation::screen;
       }},
      {"nine lights", [](model::Scene& s) { s.lights.resize(9, s.lights[0]); }},
      {"a texture", [](model::Scene& s) {
         s.materials[0].texture.kind = model::TextureKind::checker;
       }},
      {"reflection", [](model::Scene& s) { s.materials[0].reflect = 0.5; }},
  };
  for (const auto& [name, change] : cases) {
    model::Scene scene = gouraud_scene();
    change(scene);
    EXPECT_EQ(program_of(scene), Program::vertex_lighting) << name;
  }
}

TEST(MesaPrograms, PhongShadingIsLitPerPixelAndAUserShaderDrawsEverything) {
  model::Scene scene = gouraud_scene();
  scene.objects[0].shading = model::Shading::phong;
  EXPECT_EQ(program_of(scene), Program::pixel_lighting);
  Options options;
  options.fragment_shader = "mine.frag";
  scene.objects[0].shading = model::Shading::flat;
  EXPECT_EQ(program_of(scene, options), Program::user);
}

TEST(MesaClassify, RefusesWhatARasterizerCannotDraw) {
  model::Scene scene = gouraud_scene();
  scene.trace = true;
  EXPECT_EQ(fidelity_of(scene, "traced reflection"), Fidelity::not_expressible);
  scene = gouraud_scene();
  scene.lights.resize(33, scene.lights[0]);
  EXPECT_EQ(fidelity_of(scene, "33 lights"), Fidelity::not_expressible);
  const model::Scene sphere =
      model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/analytic_sphere.json");
  EXPECT_EQ(fidelity_of(sphere, "analytic sphere"), Fidelity::not_expressible);
}

TEST(MesaClassify, FixedFunctionTwoSidedGouraudIsApproximate) {
  model::Scene scene = gouraud_scene();
  scene.two_sided = true;
  EXPECT_EQ(fidelity_of(scene, "two-sided lighting"), Fidelity::approximate);
  scene.objects[0].shading = model::Shading::phong;  // GLSL turns each normal: exact
  const auto terms = classify(scene);
  EXPECT_TRUE(std::none_of(terms.begin(), terms.end(), [](const TermClass& t) {
    return t.term.rfind("two-sided", 0) == 0;
  }));
}

TEST(MesaRender, RefusesANotExpressibleSceneBeforeAnyProcessStarts) {
  const model::Scene sphere =
      model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/analytic_sphere.json");
  EXPECT_THROW(render(sphere, {}), model::NotExpressible);
}

}  // namespace
}  // namespace shadeproof::mesa
