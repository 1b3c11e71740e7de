// scene.json → Scene: every key of the format, and every default.
#include "test_support.hpp"

#include <cmath>

namespace shadeproof::model::testing {
namespace {

TEST(SceneLoad, ReadsEveryTopLevelAndCameraKey) {
  const Scene s = load_scene(kData + "/good/full.json");
  EXPECT_EQ(s.path, kData + "/good/full.json");
  EXPECT_EQ(s.name, "every key");
  EXPECT_EQ(s.camera.eye, Vec3(1, 2, 3));
  EXPECT_EQ(s.camera.target, Vec3(0, 0.5, 0));
  EXPECT_EQ(s.camera.up, Vec3(0, 1, 0));
  EXPECT_EQ(s.camera.fov_y_deg, 40);
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_EQ(s.camera.height, 200);
  EXPECT_EQ(s.camera.near_plane, 0.5);
  EXPECT_EQ(s.camera.far_plane, 50);
  EXPECT_EQ(s.background, Color(0.1, 0.2, 0.3));
  EXPECT_EQ(s.global_ambient, Color(0.05, 0.06, 0.07));
  EXPECT_EQ(s.viewer, Viewer::infinite);
  EXPECT_TRUE(s.two_sided);
  EXPECT_TRUE(s.trace);
  EXPECT_EQ(s.max_trace_depth, 7);
  EXPECT_EQ(s.environment.kind, EnvironmentKind::sky);
  EXPECT_EQ(s.environment.zenith, Color(0.1, 0.2, 0.8));
  EXPECT_EQ(s.environment.horizon, Color(0.8, 0.8, 0.9));
  EXPECT_EQ(s.environment.ground, Color(0.2, 0.2, 0.1));
  EXPECT_EQ(s.environment.checker, Color(0.01, 0.02, 0.03));
  EXPECT_EQ(s.environment.checker_cells, 4);
}

TEST(SceneLoad, ReadsLightsInBothColourStyles) {
  const Scene s = load_scene(kData + "/good/full.json");
  ASSERT_EQ(s.lights.size(), 3u);
  const Light& a = s.lights[0];
  EXPECT_EQ(a.type, LightType::point);
  EXPECT_EQ(a.position, Vec3(2, 4, 6));
  EXPECT_EQ(a.ambient, Color(0.1, 0.1, 0.1));
  EXPECT_EQ(a.diffuse, Color(0.9, 0.8, 0.7));
  EXPECT_EQ(a.specular, Color(0.5, 0.5, 0.5));
  EXPECT_EQ(a.attenuation.form, AttenuationForm::polynomial);
  EXPECT_EQ(a.attenuation.k0, 1);
  EXPECT_EQ(a.attenuation.k1, 0.1);
  EXPECT_EQ(a.attenuation.k2, 0.01);
  EXPECT_TRUE(a.attenuation.clamp);

  // color [1, 0.5, 0.25] with intensities 0.2, 2, 4 (products exact except 0.2·0.5 etc.,
  // compared with the same double products).
  const Light& b = s.lights[1];
  EXPECT_EQ(b.ambient, Color(0.2, 0.5 * 0.2, 0.25 * 0.2));
  EXPECT_EQ(b.diffuse, Color(2, 1, 0.5));
  EXPECT_EQ(b.specular, Color(4, 2, 1));
  EXPECT_EQ(b.attenuation.form, AttenuationForm::inverse_square);

  const Light& c = s.lights[2];
  EXPECT_EQ(c.type, LightType::directional);
  EXPECT_DOUBLE_EQ(c.direction.x(), 0.0);
  EXPECT_DOUBLE_EQ(c.direction.y(), -0.6);  // (0, −3, −4)/5
  EXPECT_DOUBLE_EQ(c.direction.z(), -0.8);
  EXPECT_EQ(c.ambient, Color(0, 0, 0));
  EXPECT_EQ(c.diffuse, Color(0.3, 0.3, 0.3));
  EXPECT_EQ(c.specular, Color(1, 1, 1));
  EXPECT_EQ(c.attenuation.form, AttenuationForm::none);
}

TEST(SceneLoad, ColorStyleDefaultsToNoAmbientAndUnitIntensities) {
  const Scene s = parse(with(minimal_scene(), "/lights",
                             json::parse(R"([{"type": "point", "position": [0, 1, 0],
                                              "color": [0.5, 0.25, 2]}])")));
  EXPECT_EQ(s.lights[0].ambient, Color(0, 0, 0));
  EXPECT_EQ(s.lights[0].diffuse, Color(0.5, 0.25, 2));
  EXPECT_EQ(s.lights[0].specular, Color(0.5, 0.25, 2));
}

TEST(SceneLoad, PolynomialAttenuationDefaults) {
  const Scene s = parse(with(minimal_scene(), "/lights",
                             json::parse(R"([{"type": "point", "position": [0, 1, 0],
                                              "attenuation": {"k2": 0.5}}])")));
  const Attenuation& att = s.lights[0].attenuation;
  EXPECT_EQ(att.form, AttenuationForm::polynomial);
  EXPECT_EQ(att.k0, 1);
  EXPECT_EQ(att.k1, 0);
  EXPECT_EQ(att.k2, 0.5);
  EXPECT_FALSE(att.clamp);
}

TEST(SceneLoad, ReadsMaterialsSortedByName) {
  const Scene s = load_scene(kData + "/good/full.json");
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].name, "glass");
  EXPECT_EQ(s.materials[1].name, "gold");
  EXPECT_EQ(s.materials[2].name, "plastic");
  const Material& gold = s.materials[1];
  EXPECT_EQ(gold.ambient, Color(0.2, 0.15, 0.05));
  EXPECT_EQ(gold.diffuse, Color(0.7, 0.5, 0.1));
  EXPECT_EQ(gold.specular, Color(0.9, 0.8, 0.5));
  EXPECT_EQ(gold.emission, Color(0.01, 0, 0));
  EXPECT_EQ(gold.shininess, 64);
  EXPECT_EQ(gold.specular_model, SpecularModel::cook_torrance);
  EXPECT_EQ(gold.cook_torrance.roughness, 0.2);
  EXPECT_EQ(gold.cook_torrance.distribution, Distribution::ggx);
  EXPECT_EQ(gold.cook_torrance.fresnel, FresnelForm::exact);
  EXPECT_EQ(gold.cook_torrance.f0, Color(0.9, 0.7, 0.3));
  EXPECT_EQ(gold.reflect, 0.3);
  EXPECT_EQ(gold.refract, 0.1);
  EXPECT_EQ(gold.ior, 1.33);
  // ior 1.5 → F0 = (0.5/2.5)² = 0.04 (in double: 0.2² rounded, as 0.2·0.2).
  EXPECT_EQ(s.materials[0].cook_torrance.f0, Color::Constant(0.2 * 0.2));
  EXPECT_EQ(s.materials[2].specular_model, SpecularModel::phong);
  EXPECT_EQ(s.materials[2].shininess, 0);
  // The texture: given on plastic, none elsewhere.
  EXPECT_EQ(gold.texture.kind, TextureKind::none);
  const Texture& checker = s.materials[2].texture;
  EXPECT_EQ(checker.kind, TextureKind::checker);
  EXPECT_EQ(checker.colors[0], Color(1, 0.9, 0.8));
  EXPECT_EQ(checker.colors[1], Color(0.1, 0.2, 0.3));
  EXPECT_EQ(checker.size, 0.3);
}

TEST(SceneLoad, CheckerSizeDefaultsToOne) {
  const Scene s = load_scene(kData + "/good/minimal.json");
  EXPECT_EQ(s.materials[0].texture.kind, TextureKind::none);
  const json scene = with(minimal_scene(), "/materials/white/texture",
                          {{"type", "checker"}, {"colors", {{1, 1, 1}, {0, 0, 0}}}});
  const Scene t = parse(scene);
  EXPECT_EQ(t.materials[0].texture.kind, TextureKind::checker);
  EXPECT_EQ(t.materials[0].texture.size, 1.0);
  EXPECT_EQ(t.materials[0].texture.colors[1], Color(0, 0, 0));
}

TEST(SceneLoad, ReadsEveryObjectKey) {
  const Scene s = load_scene(kData + "/good/full.json");
  ASSERT_EQ(s.objects.size(), 6u);
  const Object& floor = s.objects[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.source, "plane");
  EXPECT_EQ(floor.material, 2);
  EXPECT_EQ(floor.shading, Shading::flat);
  EXPECT_EQ(floor.normals, NormalSource::face);
  EXPECT_EQ(floor.cull, Cull::back);
  EXPECT_EQ(floor.mesh.triangles.size(), 2u * 2 * 3);

  const Object& ball = s.objects[1];
  EXPECT_EQ(ball.name, "object1");
  EXPECT_EQ(ball.source, "uv_sphere");
  EXPECT_EQ(ball.material, 1);
  EXPECT_EQ(ball.shading, Shading::gouraud);
  EXPECT_EQ(ball.normals, NormalSource::analytic);
  EXPECT_EQ(ball.interpolation, Interpolation::screen);
  EXPECT_EQ(ball.cull, Cull::front);
  EXPECT_EQ(ball.mesh.triangles.size(), 2u * 12 * 7);
  EXPECT_EQ(ball.mesh.positions[0], Vec3(0, 0.5, 0));

  EXPECT_EQ(s.objects[2].source, "torus");
  EXPECT_EQ(s.objects[2].vertex_weighting, VertexWeighting::angle);
  EXPECT_EQ(s.objects[2].mesh.triangles.size(), 2u * 16 * 8);
  EXPECT_EQ(s.objects[3].source, "cube");
  EXPECT_EQ(s.objects[3].vertex_weighting, VertexWeighting::area);
  EXPECT_EQ(s.objects[3].mesh.positions[0].cwiseAbs(), Vec3(1, 1, 1));

  const Object& tri = s.objects[4];
  EXPECT_EQ(tri.source, "obj:../obj/triangle_normals.obj");
  EXPECT_EQ(tri.normals, NormalSource::file);
  EXPECT_EQ(tri.mesh.file_normals.size(), 3u);

  const Object& sphere = s.objects[5];
  EXPECT_EQ(sphere.kind, ObjectKind::sphere);
  EXPECT_EQ(sphere.source, "sphere");
  EXPECT_EQ(sphere.center, Vec3(0, 1, 0));
  EXPECT_EQ(sphere.radius, 0.25);
  EXPECT_EQ(sphere.normals, NormalSource::analytic);
  EXPECT_EQ(sphere.transform, Mat4::Identity());
}

TEST(SceneLoad, DefaultsOfEveryOptionalKey) {
  const Scene s = parse(minimal_scene());
  EXPECT_EQ(s.name, "test");  // the file stem
  EXPECT_EQ(s.camera.near_plane, 0.1);
  EXPECT_EQ(s.camera.far_plane, 1000);
  EXPECT_EQ(s.background, Color(0, 0, 0));
  EXPECT_EQ(s.global_ambient, Color(0, 0, 0));
  EXPECT_EQ(s.viewer, Viewer::local);
  EXPECT_FALSE(s.two_sided);
  EXPECT_FALSE(s.trace);
  EXPECT_EQ(s.max_trace_depth, 5);
  EXPECT_EQ(s.environment.kind, EnvironmentKind::none);
  EXPECT_TRUE(s.lights.empty());
  const Material& m = s.materials.at(0);
  EXPECT_EQ(m.ambient, Color(0, 0, 0));
  EXPECT_EQ(m.specular, Color(0, 0, 0));
  EXPECT_EQ(m.emission, Color(0, 0, 0));
  EXPECT_EQ(m.shininess, 1);
  EXPECT_EQ(m.specular_model, SpecularModel::blinn);
  EXPECT_EQ(m.cook_torrance.roughness, 0.3);
  EXPECT_EQ(m.cook_torrance.distribution, Distribution::beckmann);
  EXPECT_EQ(m.cook_torrance.fresnel, FresnelForm::schlick);
  EXPECT_EQ(m.cook_torrance.f0, Color(0.04, 0.04, 0.04));
  EXPECT_EQ(m.reflect, 0);
  EXPECT_EQ(m.refract, 0);
  EXPECT_EQ(m.ior, 1.5);
  const Object& o = s.objects.at(0);
  EXPECT_EQ(o.name, "object0");
  EXPECT_EQ(o.shading, Shading::phong);
  EXPECT_EQ(o.normals, NormalSource::vertex);
  EXPECT_EQ(o.vertex_weighting, VertexWeighting::average);
  EXPECT_EQ(o.interpolation, Interpolation::perspective);
  EXPECT_EQ(o.cull, Cull::none);
  EXPECT_EQ(o.transform, Mat4::Identity());
  // Cube size 1: corners at ±0.5.
  EXPECT_EQ(o.mesh.positions[0].cwiseAbs(), Vec3(0.5, 0.5, 0.5));
}

TEST(SceneLoad, DefaultsOfLightsShapesAndSky) {
  const Scene s = load_scene(kData + "/good/lights_only_defaults.json");
  EXPECT_EQ(s.environment.kind, EnvironmentKind::none);
  ASSERT_EQ(s.lights.size(), 2u);
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.ambient, Color(0, 0, 0));
    EXPECT_EQ(l.diffuse, Color(1, 1, 1));
    EXPECT_EQ(l.specular, Color(1, 1, 1));
    EXPECT_EQ(l.attenuation.form, AttenuationForm::none);
  }
  EXPECT_EQ(s.lights[1].direction, Vec3(1, 0, 0));
  EXPECT_EQ(s.objects[0].mesh.triangles.size(), 2u);            // plane 1×1 division
  EXPECT_EQ(s.objects[1].mesh.triangles.size(), 2u * 48 * 24);  // torus 48×24
  EXPECT_EQ(s.objects[2].mesh.triangles.size(), 2u * 32 * 15);  // uv_sphere 16 stacks, 32 slices

  const Scene sky = parse(with(minimal_scene(), "/environment", {{"type", "sky"}}));
  const Environment defaults;
  EXPECT_EQ(sky.environment.kind, EnvironmentKind::sky);
  EXPECT_EQ(sky.environment.zenith, defaults.zenith);
  EXPECT_EQ(sky.environment.horizon, defaults.horizon);
  EXPECT_EQ(sky.environment.ground, defaults.ground);
  EXPECT_EQ(sky.environment.checker, defaults.checker);
  EXPECT_EQ(sky.environment.checker_cells, 8);
}

TEST(SceneLoad, IntegralFloatsAreIntegers) {
  const Scene s = parse(with(minimal_scene(), "/camera/width", 32.0));
  EXPECT_EQ(s.camera.width, 32);
}

TEST(SceneLoad, AnalyticSphereTakesAnalyticNormalsWhenAbsent) {
  const Scene s = parse(with(minimal_scene(), "/objects/0/shape",
                             {{"type", "sphere"}, {"center", {1, 2, 3}}, {"radius", 2}}));
  EXPECT_EQ(s.objects[0].kind, ObjectKind::sphere);
  EXPECT_EQ(s.objects[0].normals, NormalSource::analytic);
  EXPECT_TRUE(s.objects[0].mesh.triangles.empty());
}

TEST(SceneLoad, PixelBudgetIsInclusive) {
  LoadOptions options;
  options.max_pixels = 64 * 48;
  EXPECT_NO_THROW(parse(minimal_scene(), options));
}

}  // namespace
}  // namespace shadeproof::model::testing
