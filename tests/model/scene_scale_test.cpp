// Directions and transforms are judged whatever their scale: a tiny up is an up, a huge
// scale is not singular, and what is refused is refused for what it is.
#include "test_support.hpp"

namespace shadeproof::model::testing {
namespace {

TEST(SceneScale, TinyUpIsAnUpAndIsKeptUnit) {
  for (const double s : {1e-300, 1e-150, 1.0, 1e150, 1e300}) {
    SCOPED_TRACE(s);
    const Scene scene = parse(with(minimal_scene(), "/camera/up", {0, s, 0}));
    EXPECT_EQ(scene.camera.up, Vec3(0, 1, 0));
  }
  const Scene oblique = parse(with(minimal_scene(), "/camera/up", {3e-300, 4e-300, 0}));
  EXPECT_NEAR(oblique.camera.up.norm(), 1.0, 1e-15);
  EXPECT_NEAR(oblique.camera.up.x(), 0.6, 1e-15);
}

TEST(SceneScale, ParallelUpIsRefusedAtAnyScale) {
  // minimal.json looks from z = 5 at the origin: along −z.
  for (const double s : {1e-300, 1.0, 1e300})
    expect_refused(with(minimal_scene(), "/camera/up", {0, 0, -s}), "/camera/up",
                   "must not be parallel to the view direction");
}

TEST(SceneScale, EyeAndTargetMustDifferInFloat32) {
  expect_refused(with(minimal_scene(), "/camera/target", {0, 0, 5 + 1e-12}), "/camera/target",
                 "must differ from eye also in float32");
  expect_refused(with(with(minimal_scene(), "/camera/eye", {0, 0, 1e-300}), "/camera/target",
                      {0, 0, 0}),
                 "/camera/target", "must differ from eye also in float32");
}

TEST(SceneScale, HugeOrTinyScaleIsNotSingular) {
  for (const double s : {1e-150, 1e150}) {
    SCOPED_TRACE(s);
    const Scene scene = parse(with(minimal_scene(), "/objects/0/transform", {{"scale", s}}));
    EXPECT_EQ(scene.objects[0].transform(0, 0), s);
  }
}

TEST(SceneScale, SingularIsSingularAtAnyScale) {
  for (const double s : {1e-150, 1.0, 1e150}) {
    SCOPED_TRACE(s);
    // Rows 0 and 1 are parallel: rank 2 whatever s is.
    expect_refused(with(minimal_scene(), "/objects/0/transform",
                        {{"matrix", {s, s, 0, 0, 2 * s, 2 * s, 0, 0, 0, 0, s, 0, 0, 0, 0, 1}}}),
                   "/objects/0/transform", "the transform is singular");
  }
}

}  // namespace
}  // namespace shadeproof::model::testing
