// Raycast visibility: an analytic sphere derived by hand, Whitted reflection and refraction
// with the depth limit, and raster against raycast on a Phong-shaded mesh sphere.
#include "scenes.hpp"

#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace shadeproof::reference {
namespace {

using testing::base_scene;
using testing::options;

// A unit sphere at the origin seen from (0, 0, 4) on a 17×17 image: the centre pixel (8, 8)
// looks straight down −z and hits (0, 0, 1) with N = V = (0, 0, 1) at t = 3.
model::Scene sphere_scene() {
  model::Scene s = base_scene(17);
  model::Object o;
  o.name = "ball";
  o.kind = model::ObjectKind::sphere;
  o.source = "sphere";
  o.radius = 1.0;
  s.objects.push_back(o);
  s.environment.kind = model::EnvironmentKind::sky;
  s.environment.horizon = {0.875, 0.75, 0.625};
  return s;
}

TEST(Raycast, AnalyticSphereCentrePixel) {
  model::Scene s = sphere_scene();
  RenderLog log;
  const model::Image img = render(s, options(113, VisibilityRequest::automatic), &log);
  EXPECT_EQ(log.visibility, model::Visibility::raycast);
  const std::size_t i = img.index(8, 8);
  ASSERT_EQ(img.id[i], 1u);
  EXPECT_EQ(img.depth[i], 3.0f);
  // N·L = 1 with the directional light along −z: I = Kd⊗Id.
  EXPECT_EQ(img.r[i], 0.5f);
  EXPECT_EQ(img.g[i], 0.25f);
  EXPECT_EQ(img.b[i], 0.75f);
  EXPECT_EQ(img.id[img.index(0, 0)], 0u);  // the corner ray misses the ball
}

TEST(Raycast, RasterRefusesAnalyticSpheres) {
  EXPECT_THROW(render(sphere_scene(), options(53, VisibilityRequest::raster)),
               model::NotExpressible);
}

// reflect = ½: at the centre R_v = V = (0, 0, 1), env((0,0,1)) = horizon (y = 0). Traced, the
// reflected ray leaves the scene and takes the same env(d).
TEST(Raycast, ReflectionLooksUpOrTracesTheEnvironment) {
  model::Scene s = sphere_scene();
  s.materials[0].reflect = 0.5;
  for (bool trace : {false, true}) {
    s.trace = trace;
    const model::Image img = render(s, options(113, VisibilityRequest::raycast));
    const std::size_t i = img.index(8, 8);
    EXPECT_EQ(img.r[i], 0.5f + 0.5f * 0.875f) << "trace " << trace;
    EXPECT_EQ(img.g[i], 0.25f + 0.5f * 0.75f) << "trace " << trace;
    EXPECT_EQ(img.b[i], 0.75f + 0.5f * 0.625f) << "trace " << trace;
  }
}

// refract = 1, no direct light: at normal incidence the traced ray goes straight through the
// centre, leaves at (0, 0, −1) (η inverted, still normal incidence) and takes
// env((0,0,−1)) = horizon. Three rays per path are needed; with max_trace_depth = 2 the ray
// leaving the sphere is beyond the limit and gives black.
TEST(Raycast, RefractionThroughTheSphereAndTheDepthLimit) {
  model::Scene s = sphere_scene();
  s.materials[0].diffuse = {0, 0, 0};
  s.materials[0].refract = 1.0;
  s.trace = true;
  s.max_trace_depth = 3;
  const model::Image img = render(s, options(113, VisibilityRequest::raycast));
  const std::size_t i = img.index(8, 8);
  EXPECT_EQ(img.r[i], 0.875f);
  EXPECT_EQ(img.g[i], 0.75f);
  EXPECT_EQ(img.b[i], 0.625f);
  s.max_trace_depth = 2;
  const model::Image cut = render(s, options(113, VisibilityRequest::raycast));
  EXPECT_EQ(cut.r[i], 0.0f);
  EXPECT_EQ(cut.g[i], 0.0f);
  EXPECT_EQ(cut.b[i], 0.0f);
  EXPECT_EQ(cut.id[i], 1u);
}

// A Phong-shaded mesh sphere with analytic normals, raster and raycast: away from the
// silhouette (every neighbour covered in both), the colours differ only through the snapping
// of the vertices (≤ 1/512 pixel, a few 1e-4 of a barycentric on triangles ~3 pixels wide).
TEST(Raycast, RasterAndRaycastAgreeOnAPhongSphere) {
  model::Scene s = base_scene(48);
  s.camera.eye = {0, 0, 3};
  s.camera.fov_y_deg = 60;
  s.lights[0].type = model::LightType::point;
  s.lights[0].position = {2, 3, 4};
  s.materials[0].specular = {0.4, 0.4, 0.4};
  s.materials[0].shininess = 16;
  s.materials[0].specular_model = model::SpecularModel::phong;
  model::Object o;
  o.name = "mesh ball";
  o.mesh = testing::test_sphere(1.0, 12, 24);
  o.normals = model::NormalSource::analytic;
  o.shading = model::Shading::phong;
  s.objects.push_back(o);
  const model::Image raster = render(s, options(64, VisibilityRequest::raster));
  const model::Image ray = render(s, options(64, VisibilityRequest::raycast));
  int compared = 0;
  for (int y = 1; y < 47; ++y)
    for (int x = 1; x < 47; ++x) {
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::size_t n = raster.index(x + dx, y + dy);
          interior &= raster.id[n] != 0 && ray.id[n] != 0;
        }
      if (!interior) continue;
      ++compared;
      const std::size_t i = raster.index(x, y);
      EXPECT_NEAR(raster.r[i], ray.r[i], 2e-3f) << x << "," << y;
      EXPECT_NEAR(raster.g[i], ray.g[i], 2e-3f) << x << "," << y;
      EXPECT_NEAR(raster.depth[i], ray.depth[i], 1e-3f) << x << "," << y;
    }
  EXPECT_GT(compared, 300);
}

// Gouraud under raycast visibility (docs/conventions.md, "Raycast visibility"): the three corner
// normals turn together, with the face — all negated when the ray sees the face's back — never
// each toward the ray, so the corner colours are fixed per triangle and side, as an
// interpolation of three colours needs. The triangle lies in z = 0, the light shines along
// −z (L = (0, 0, 1)); corners 0 and 1 have N = (0, 0, 1), corner 2 N = (0, 1, −1)/√2, which
// points away from every ray (N·d > 0): unlit (N·L < 0), where a per-ray rule would turn it
// and light it with N·L = 1/√2. Seen from behind (winding reversed, every normal given
// negated), the face rule negates all three back: the same colours, where never turning
// would leave corners 0 and 1 unlit.
TEST(Raycast, GouraudCornerNormalsTurnWithTheFaceNotEachTowardTheRay) {
  const double r = 1.0 / std::sqrt(2.0);
  for (const bool back : {false, true}) {
    model::Scene s = base_scene(32);
    model::Object o = testing::triangle_object({-2, -2, 0}, {2, -2, 0}, {0, 2, 0});
    o.shading = model::Shading::gouraud;
    o.normals = model::NormalSource::file;
    o.mesh.file_normals = {{0, 0, 1}, {0, 0, 1}, {0, r, -r}};
    if (back) {
      o.mesh.triangles = {{0u, 2u, 1u}};  // clockwise from the eye: its back is seen
      for (auto& n : o.mesh.file_normals) n = -n;
    }
    s.objects.push_back(o);
    const model::Image img = render(s, options(113, VisibilityRequest::raycast));
    // Corner lighting N·L per original vertex 0, 1, 2 (Kd⊗Id·max(N·L, 0), Id = 1).
    const std::array<double, 3> lit = {1.0, 1.0, 0.0};
    int checked = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const std::size_t i = img.index(x, y);
        if (img.id[i] == 0) continue;
        // The pixel centre's ray meets z = 0 at X = (x + ½ − 16)/4, Y = (16 − y − ½)/4;
        // barycentrics of (X, Y) over the vertices (−2, −2), (2, −2), (0, 2).
        const double X = (x + 0.5 - 16) / 4, Y = (16 - y - 0.5) / 4;
        const double c2 = (Y + 2) / 4, c1 = (X + 2 - 2 * c2) / 4, c0 = 1 - c1 - c2;
        const double weight = c0 * lit[0] + c1 * lit[1] + c2 * lit[2];
        EXPECT_NEAR(img.r[i], 0.5 * weight, 1e-6) << (back ? "back " : "front ") << x << "," << y;
        EXPECT_NEAR(img.b[i], 0.75 * weight, 1e-6) << (back ? "back " : "front ") << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 100);
  }
}

// An object's interpolation "screen" has no meaning in raycast visibility (a hit takes its
// exact 3D barycentrics): the render log says so, and the raster render does not.
TEST(Raycast, ScreenInterpolationIsSaidToBeUnused) {
  model::Scene s = base_scene(16);
  model::Object o = testing::triangle_object({-2, -2, 0}, {2, -2, 0}, {0, 2, 0});
  o.name = "screen triangle";
  o.shading = model::Shading::gouraud;
  o.normals = model::NormalSource::vertex;
  o.interpolation = model::Interpolation::screen;
  s.objects.push_back(o);
  auto noted = [](const RenderLog& log) {
    for (const std::string& note : log.notes)
      if (note.find("interpolation \"screen\" is not used in raycast visibility (object "
                    "'screen triangle')") != std::string::npos)
        return true;
    return false;
  };
  RenderLog ray, raster;
  render(s, options(53, VisibilityRequest::raycast), &ray);
  render(s, options(53, VisibilityRequest::raster), &raster);
  EXPECT_TRUE(noted(ray));
  EXPECT_FALSE(noted(raster));
}

}  // namespace
}  // namespace shadeproof::reference
