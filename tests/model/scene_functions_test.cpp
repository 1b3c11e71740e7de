// scene.hpp's free functions, and transforms as the loader builds them.
#include "test_support.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace shadeproof::model::testing {
namespace {

TEST(PrimitiveIds, CountAndFirstIdFollowSceneOrder) {
  json scene = minimal_scene();  // cube: 12 triangles
  scene["objects"].push_back({{"shape", {{"type", "sphere"}, {"center", {0, 0, 0}}, {"radius", 1}}},
                              {"material", "white"}});
  scene["objects"].push_back({{"shape", {{"type", "plane"}, {"divisions", {2, 1}}}},
                              {"material", "white"}});
  const Scene s = parse(scene);
  EXPECT_EQ(primitive_count(s), 12u + 1u + 4u);
  EXPECT_EQ(first_primitive_id(s, 0), 0u);
  EXPECT_EQ(first_primitive_id(s, 1), 12u);
  EXPECT_EQ(first_primitive_id(s, 2), 13u);
  EXPECT_EQ(first_primitive_id(s, 3), 17u);  // one past the end: the count
  EXPECT_TRUE(needs_raycast(s));
}

TEST(NeedsRaycast, OnlyForAnalyticSpheresOrTrace) {
  EXPECT_FALSE(needs_raycast(parse(minimal_scene())));
  EXPECT_TRUE(needs_raycast(parse(with(minimal_scene(), "/trace", true))));
}

TEST(Transform, ScaleThenRotateThenTranslate) {
  const Scene s = parse(with(minimal_scene(), "/objects/0/transform",
                             json::parse(R"({"translate": [1, 2, 3], "scale": [2, 3, 4],
                                             "rotate": {"axis": [0, 0, 5], "degrees": 90}})")));
  const Mat4& m = s.objects[0].transform;
  // x̂ → scale 2 → rotate 90° about +z → (0, 2, 0) → translate → (1, 4, 3).
  EXPECT_EQ((m * Eigen::Vector4d(1, 0, 0, 1)).head<3>(), Vec3(1, 4, 3));
  // ŷ → (0, 3, 0) → (−3, 0, 0) → (−2, 2, 3); exact because cos 90° is exactly 0.
  EXPECT_EQ((m * Eigen::Vector4d(0, 1, 0, 1)).head<3>(), Vec3(-2, 2, 3));
  EXPECT_EQ((m * Eigen::Vector4d(0, 0, 1, 1)).head<3>(), Vec3(1, 2, 7));
  EXPECT_EQ(m.row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

TEST(Transform, RotationsApplyInArrayOrder) {
  const Scene s = parse(with(minimal_scene(), "/objects/0/transform",
                             json::parse(R"({"rotate": [{"axis": [0, 0, 1], "degrees": 90},
                                                        {"axis": [1, 0, 0], "degrees": 90}]})")));
  // x̂ → about z → ŷ → about x → ẑ. (The other order would leave x̂ at ŷ.)
  EXPECT_EQ((s.objects[0].transform * Eigen::Vector4d(1, 0, 0, 0)).head<3>(), Vec3(0, 0, 1));
}

TEST(Transform, GeneralAngleMatchesRodrigues) {
  const Scene s = parse(with(minimal_scene(), "/objects/0/transform",
                             json::parse(R"({"rotate": {"axis": [1, 2, 2], "degrees": -410}})")));
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(-50.0 * std::numbers::pi / 180.0, Vec3(1, 2, 2) / 3.0).toRotationMatrix();
  EXPECT_LT((s.objects[0].transform.topLeftCorner<3, 3>() - expected).cwiseAbs().maxCoeff(), 4e-16);
}

TEST(Transform, UniformScaleAndMatrix) {
  const Scene a = parse(with(minimal_scene(), "/objects/0/transform", {{"scale", 0.5}}));
  EXPECT_EQ(a.objects[0].transform.diagonal(), Eigen::Vector4d(0.5, 0.5, 0.5, 1));
  const Scene b = parse(with(minimal_scene(), "/objects/0/transform",
                             {{"matrix", {1, 2, 0, 4, 0, 1, 0, 5, 0, 0, 3, 6, 0, 0, 0, 1}}}));
  EXPECT_EQ(b.objects[0].transform(0, 1), 2);  // row-major
  EXPECT_EQ(b.objects[0].transform(2, 3), 6);
}

TEST(RoundedToFloat32, EveryNumberIsRoundedToFloat) {
  // Every number written as a decimal that float cannot represent exactly.
  const Scene s = load_scene(kData + "/good/full.json");
  const Scene r = rounded_to_float32(s);
  // Through a volatile: GCC 12.2 -O2 folds (double)(float)x away when it vectorises.
  auto rounded = [](double x) {
    volatile float f = static_cast<float>(x);
    return static_cast<double>(f);
  };
  auto check = [&](double original, double result, const char* what) {
    EXPECT_EQ(result, rounded(original)) << what;
  };
  auto check3 = [&](const Vec3& original, const Vec3& result, const char* what) {
    for (int i = 0; i < 3; ++i) check(original[i], result[i], what);
  };
  check3(s.camera.target, r.camera.target, "camera.target");
  EXPECT_EQ(r.camera.target.y(), 0.5);  // 0.5 is a float: unchanged
  check(s.camera.fov_y_deg, r.camera.fov_y_deg, "fov");
  check(s.camera.near_plane, r.camera.near_plane, "near");
  check3(s.background, r.background, "background");
  EXPECT_NE(r.background.x(), 0.1);  // 0.1 is not a float
  check3(s.global_ambient, r.global_ambient, "ambient");
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    check3(s.lights[i].position, r.lights[i].position, "light position");
    check3(s.lights[i].direction, r.lights[i].direction, "light direction");
    check3(s.lights[i].ambient, r.lights[i].ambient, "light ambient");
    check3(s.lights[i].diffuse, r.lights[i].diffuse, "light diffuse");
    check3(s.lights[i].specular, r.lights[i].specular, "light specular");
    check(s.lights[i].attenuation.k1, r.lights[i].attenuation.k1, "k1");
    check(s.lights[i].attenuation.k2, r.lights[i].attenuation.k2, "k2");
  }
  EXPECT_NE(r.lights[0].attenuation.k1, 0.1);
  EXPECT_NE(r.lights[2].direction.y(), -0.6);
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const Material &a = s.materials[i], &b = r.materials[i];
    check3(a.ambient, b.ambient, "Ka");
    check3(a.diffuse, b.diffuse, "Kd");
    check3(a.specular, b.specular, "Ks");
    check3(a.emission, b.emission, "E");
    check3(a.cook_torrance.f0, b.cook_torrance.f0, "f0");
    check(a.cook_torrance.roughness, b.cook_torrance.roughness, "roughness");
    check(a.reflect, b.reflect, "reflect");
    check(a.refract, b.refract, "refract");
    check(a.ior, b.ior, "ior");
    check3(a.texture.colors[0], b.texture.colors[0], "texture colour 0");
    check3(a.texture.colors[1], b.texture.colors[1], "texture colour 1");
    check(a.texture.size, b.texture.size, "texture size");
  }
  EXPECT_NE(r.materials[2].texture.size, 0.3);
  EXPECT_NE(r.materials[1].ior, 1.33);
  EXPECT_NE(r.materials[1].cook_torrance.roughness, 0.2);
  EXPECT_NE(r.materials[0].cook_torrance.f0.x(), 0.04);
  check3(s.environment.zenith, r.environment.zenith, "zenith");
  check3(s.environment.checker, r.environment.checker, "checker");
  EXPECT_NE(r.environment.checker.x(), 0.01);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Object &a = s.objects[i], &b = r.objects[i];
    ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
    for (std::size_t v = 0; v < a.mesh.positions.size(); ++v)
      check3(a.mesh.positions[v], b.mesh.positions[v], "position");
    for (std::size_t v = 0; v < a.mesh.analytic_normals.size(); ++v)
      check3(a.mesh.analytic_normals[v], b.mesh.analytic_normals[v], "analytic normal");
    for (std::size_t v = 0; v < a.mesh.file_normals.size(); ++v)
      check3(a.mesh.file_normals[v], b.mesh.file_normals[v], "file normal");
    for (int k = 0; k < 16; ++k) check(a.transform(k / 4, k % 4), b.transform(k / 4, k % 4), "transform");
    check3(a.center, b.center, "center");
    check(a.radius, b.radius, "radius");
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  }
  // The torus (object 2) is rotated by 45°: its matrix holds √½·0.5, not a float.
  EXPECT_NE(r.objects[2].transform(0, 0), s.objects[2].transform(0, 0));
  EXPECT_NE(r.objects[4].mesh.file_normals[1].y(), 0.6);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.camera.width, s.camera.width);
}

}  // namespace
}  // namespace shadeproof::model::testing
