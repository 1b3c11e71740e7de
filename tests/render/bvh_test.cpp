// The bounding volume hierarchy only proposes candidates: the nearest hit it finds is the one
// a test of every primitive finds, for seeded random rays through a sphere mesh.
#include "raycast.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <random>

namespace shadeproof::reference {
namespace {

TEST(Bvh, NearestHitEqualsTestingEveryPrimitive) {
  using S = double;
  model::Scene scene = testing::base_scene();
  model::Object ball;
  ball.mesh = testing::test_sphere(1.0, 16, 32);
  scene.objects.push_back(ball);
  model::Object sphere;
  sphere.kind = model::ObjectKind::sphere;
  sphere.center = {0.5, 0.2, 0.3};
  sphere.radius = 0.6;
  scene.objects.push_back(sphere);
  const SceneS<S> sc = make_scene<S>(scene);
  const RayScene<S> rays(sc);
  const auto& tris = scene.objects[0].mesh.triangles;
  const WorldObject<S>& w = sc.objects[0];

  std::mt19937_64 rng(20231109);  // seeded: replayable
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int n = 0; n < 2000; ++n) {
    const Vec3<S> o(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const Vec3<S> target(0.8 * u(rng), 0.8 * u(rng), 0.8 * u(rng));
    const Vec3<S> d = formulas::normalize(Vec3<S>(target - o));
    // Brute force over every primitive, keeping (t, id) lexicographically smallest.
    bool found = false;
    S best_t = 0;
    std::uint32_t best_id = 0;
    for (std::uint32_t i = 0; i < tris.size(); ++i) {
      S t;
      std::array<S, 3> c;
      if (intersect_triangle(o, d, w.positions[tris[i][0]], w.positions[tris[i][1]],
                             w.positions[tris[i][2]], t, c) &&
          (!found || t < best_t)) {
        found = true;
        best_t = t;
        best_id = i;
      }
    }
    S ts;
    if (intersect_sphere(o, d, sc.objects[1].center, sc.objects[1].radius, false, ts) &&
        (!found || ts < best_t)) {
      found = true;
      best_t = ts;
      best_id = static_cast<std::uint32_t>(tris.size());
    }
    const auto hit = rays.nearest(o, d, {});
    ASSERT_EQ(found, hit.has_value()) << "ray " << n;
    if (!found) continue;
    ++hits;
    EXPECT_EQ(hit->id, best_id) << "ray " << n;
    EXPECT_EQ(hit->t, best_t) << "ray " << n;
  }
  EXPECT_GT(hits, 1500);
}

}  // namespace
}  // namespace shadeproof::reference
