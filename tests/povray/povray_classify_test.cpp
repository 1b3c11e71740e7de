// The classification table: for each variation of the tiny scene, the fidelity of the term it
// changes (docs/povray.md lists the reasons).
#include "scene_fixture.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene_io.hpp"
#include "shadeproof/povray/povray_backend.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace shadeproof::povray::test {
namespace {

struct Row {
  const char* what;
  std::function<void(model::Scene&)> change;
  const char* term;  // a substring of the term's name
  Fidelity expected;
};

void polynomial(model::Scene& s, double k0, double k1, double k2, bool clamp = false) {
  s.lights[0].attenuation = {model::AttenuationForm::polynomial, k0, k1, k2, clamp};
}

const Row kTable[] = {
    {"base camera", [](model::Scene&) {}, "camera", Fidelity::exact},
    // A field of view the reference renders but POV-Ray's camera cannot take (its direction
    // 1/(2·tan(fov/2)) overflows at 1e-320°): not expressible, where the exporter crashed.
    {"tiny fov", [](model::Scene& s) { s.camera.fov_y_deg = 1e-320; }, "camera",
     Fidelity::not_expressible},
    {"small fov", [](model::Scene& s) { s.camera.fov_y_deg = 1e-12; }, "camera",
     Fidelity::not_expressible},
    {"narrow fov", [](model::Scene& s) { s.camera.fov_y_deg = 1e-6; }, "camera", Fidelity::exact},
    {"k0+k1·d", [](model::Scene&) {}, "attenuation 1/(k0+k1·d) on light 0", Fidelity::exact},
    {"k0+k2·d²", [](model::Scene& s) { polynomial(s, 1, 0, 0.25); },
     "attenuation 1/(k0+k2·d²) on light 0", Fidelity::exact},
    {"k1·d alone", [](model::Scene& s) { polynomial(s, 0, 2, 0); },
     "attenuation 1/(k0+k1·d) on light 0", Fidelity::exact},
    {"three-term", [](model::Scene& s) { polynomial(s, 1, 0.5, 0.25); },
     "attenuation 1/(k0+k1·d+k2·d²) on light 0", Fidelity::not_expressible},
    {"inverse square",
     [](model::Scene& s) { s.lights[0].attenuation = {model::AttenuationForm::inverse_square}; },
     "attenuation 1/d² on light 0", Fidelity::exact},
    {"clamp k0 < 1", [](model::Scene& s) { polynomial(s, 0.5, 0.5, 0, true); }, "clamp",
     Fidelity::not_expressible},
    {"clamp k0 ≥ 1", [](model::Scene& s) { polynomial(s, 1, 0.5, 0, true); }, "clamp",
     Fidelity::exact},
    {"Blinn", [](model::Scene&) {}, "Blinn specular", Fidelity::exact},
    {"Phong",
     [](model::Scene& s) { s.materials[0].specular_model = model::SpecularModel::phong; },
     "Phong specular", Fidelity::exact},
    {"Cook–Torrance",
     [](model::Scene& s) { s.materials[0].specular_model = model::SpecularModel::cook_torrance; },
     "Cook–Torrance", Fidelity::not_expressible},
    {"RGB specular coefficient", [](model::Scene& s) { s.materials[0].specular = {0.5, 0.2, 0.1}; },
     "specular Ks⊗Is", Fidelity::not_expressible},
    {"separate specular colour", [](model::Scene& s) { s.lights[0].specular = {1, 0, 0}; },
     "specular Ks⊗Is", Fidelity::not_expressible},
    {"shininess 0", [](model::Scene& s) { s.materials[0].shininess = 0; }, "shininess 0",
     Fidelity::not_expressible},
    {"infinite viewer", [](model::Scene& s) { s.viewer = model::Viewer::infinite; },
     "infinite viewer", Fidelity::not_expressible},
    {"Gouraud lit", [](model::Scene& s) { s.objects[0].shading = model::Shading::gouraud; },
     "Gouraud", Fidelity::not_expressible},
    {"flat, point light", [](model::Scene& s) { s.objects[0].shading = model::Shading::flat; },
     "flat", Fidelity::not_expressible},
    {"flat, directional, no highlight",
     [](model::Scene& s) {
       s.objects[0].shading = model::Shading::flat;
       s.lights[0].type = model::LightType::directional;
       s.lights[0].attenuation = {};
       s.materials[0].specular_model = model::SpecularModel::none;
     },
     "flat shading", Fidelity::exact},
    {"one-sided", [](model::Scene& s) { s.two_sided = false; }, "one-sided",
     Fidelity::approximate},
    {"culling", [](model::Scene& s) { s.objects[0].cull = model::Cull::back; }, "culling",
     Fidelity::approximate},
    {"emission", [](model::Scene& s) { s.materials[0].emission = {0.1, 0.2, 0}; }, "emission E",
     Fidelity::exact},
    {"emission where the pigment is 0",
     [](model::Scene& s) { s.materials[0].emission = {0, 0, 0.3}; }, "emission E",
     Fidelity::not_expressible},
    {"per-light ambient, unattenuated",
     [](model::Scene& s) {
       s.lights[0].attenuation = {};
       s.lights[0].ambient = {0.1, 0.1, 0.1};
     },
     "per-light ambient", Fidelity::exact},
    {"per-light ambient, attenuated", [](model::Scene& s) { s.lights[0].ambient = {0.1, 0.1, 0.1}; },
     "per-light ambient", Fidelity::not_expressible},
    {"reflection without trace", [](model::Scene& s) { s.materials[0].reflect = 0.5; },
     "reflection weight·env", Fidelity::not_expressible},
    {"reflection traced",
     [](model::Scene& s) {
       s.materials[0].reflect = 0.5;
       s.trace = true;
     },
     "reflection weight·trace", Fidelity::exact},
    {"refraction traced",
     [](model::Scene& s) {
       s.materials[0].refract = 0.5;
       s.trace = true;
     },
     "refraction (Snell", Fidelity::exact},
    {"total internal reflection, weight < 1",
     [](model::Scene& s) {
       s.materials[0].refract = 0.5;
       s.trace = true;
     },
     "total internal reflection", Fidelity::approximate},
    {"total internal reflection, weight 1",
     [](model::Scene& s) {
       s.materials[0] = model::Material{};
       s.materials[0].refract = 1;
       s.trace = true;
     },
     "total internal reflection", Fidelity::exact},
    {"checker texture",
     [](model::Scene& s) {
       s.materials[0].texture.kind = model::TextureKind::checker;
       s.materials[0].texture.colors = {model::Color{1, 0.5, 0.25}, model::Color{0.1, 0.2, 0.3}};
       s.materials[0].texture.size = 0.5;
     },
     "checker texture", Fidelity::exact},
    {"checker texture, flat shading",
     [](model::Scene& s) {
       s.materials[0].texture.kind = model::TextureKind::checker;
       s.objects[0].shading = model::Shading::flat;
     },
     "texture under flat or Gouraud", Fidelity::not_expressible},
    {"near plane", [](model::Scene&) {}, "near and far planes", Fidelity::exact},
    {"sky environment for traced rays",
     [](model::Scene& s) {
       s.materials[0].reflect = 0.5;
       s.trace = true;
       s.environment.kind = model::EnvironmentKind::sky;
     },
     "sky environment", Fidelity::approximate},
    {"equal vertex normals unlike the face normal",
     [](model::Scene& s) {
       s.objects[0].normals = model::NormalSource::file;
       s.objects[0].mesh.file_normals.assign(3, model::Vec3(0, 0.6, 0.8));
     },
     "vertex normals", Fidelity::not_expressible},
    {"distinct vertex normals",
     [](model::Scene& s) {
       s.objects[0].normals = model::NormalSource::file;
       s.objects[0].mesh.file_normals = {{0, 0, 1}, {0, 0.6, 0.8}, {0.6, 0, 0.8}};
     },
     "interpolated vertex normals", Fidelity::exact},
};

TEST(PovrayClassify, Table) {
  for (const Row& row : kTable) {
    auto scene = tiny_scene();
    row.change(scene);
    const auto terms = classify(scene);
    const TermClass* found = nullptr;
    for (const auto& t : terms)
      if (t.term.find(row.term) != std::string::npos) found = &t;
    ASSERT_NE(found, nullptr) << row.what << ": no term containing \"" << row.term << "\"";
    EXPECT_EQ(found->fidelity, row.expected)
        << row.what << ": " << found->term << " classified " << to_string(found->fidelity)
        << " (" << found->why << ")";
  }
}

TEST(PovrayClassify, BaseSceneIsExactThroughout) {
  for (const auto& t : classify(tiny_scene()))
    EXPECT_EQ(t.fidelity, Fidelity::exact) << t.term << ": " << t.why;
}

// POV-Ray has no near plane, and neither has the raycast visibility it is compared with: the
// suite's near_plane scene (geometry crossing near = 2, a quad behind the eye) is compared.
TEST(PovrayClassify, NearPlaneIsExactAgainstRaycast) {
  const model::Scene scene =
      model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/near_plane.json");
  bool planes = false;
  for (const auto& t : classify(scene)) {
    EXPECT_NE(t.fidelity, Fidelity::not_expressible) << t.term << ": " << t.why;
    if (t.term.find("near and far planes") != std::string::npos) {
      planes = true;
      EXPECT_EQ(t.fidelity, Fidelity::exact);
    }
  }
  EXPECT_TRUE(planes);
}

TEST(PovrayClassify, RenderRefusesANotExpressibleTermNamingIt) {
  auto scene = tiny_scene();
  scene.materials[0].specular_model = model::SpecularModel::cook_torrance;
  try {
    render(scene, Options{});
    FAIL() << "expected NotExpressible";
  } catch (const model::NotExpressible& e) {
    EXPECT_NE(std::string(e.what()).find("Cook–Torrance"), std::string::npos) << e.what();
  }
}

// The exporter writes every scene it is given, a not-expressible one too (render() refuses
// it first): a tiny fov no longer ends in a non-finite number (exit 70).
TEST(PovrayClassify, TinyFovIsRefusedAndStillExports) {
  auto scene = tiny_scene();
  scene.camera.fov_y_deg = 1e-320;
  EXPECT_NO_THROW(export_sdl(scene));
  try {
    render(scene, Options{});
    FAIL() << "expected NotExpressible";
  } catch (const model::NotExpressible& e) {
    EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shadeproof::povray::test
