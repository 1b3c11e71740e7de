// The triangle set-up (fast/src/triangle_setup.cpp): each target's SIMD batches
// (setup-inl.h) give the scalar path's set-up bit for bit — every record, tile box and
// attribute, and every counter — on a mesh made to reach every branch: both orientations
// under each cull mode, zero areas, vertices behind the near plane (clipped by the scalar
// path inside a batch), outside the guard band, on pixel centres with horizontal and
// vertical edges (zero plane coefficients, whose sign reaches the weights), boxes with no
// pixel centre, triangles off screen, and non-finite colours.
#include "backend.hpp"
#include "frame.hpp"

#include "shadeproof/fast/fast_renderer.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace shadeproof::fast::testing {
namespace {

using model::Vec3;

constexpr int kSize = 96;

// A point at screen position (sx, sy) and depth w in square_view_scene(kSize).
Vec3 at(double sx, double sy, double w) {
  return {(2 * sx / kSize - 1) * w, (1 - 2 * sy / kSize) * w, 1 - w};
}

model::Scene stress_scene() {
  model::Scene s = square_view_scene(kSize);
  model::Material m;
  m.diffuse = {0.6, 0.5, 0.4};
  m.specular = {0.3, 0.3, 0.3};
  m.shininess = 20;
  s.materials.push_back(m);
  model::Light l;
  l.position = {0.5, 0.5, 2};
  s.lights.push_back(l);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> screen(-24, kSize + 24), depth(0.5, 4);
  std::uniform_int_distribution<int> kind(0, 19), eighth(-40 * 8, (kSize + 40) * 8);
  std::vector<Vec3> p;
  for (int v = 0; v < 400; ++v) {
    const int k = kind(rng);
    if (k == 0) {  // behind the near plane (w = 0.05 < 0.1)
      p.push_back(at(screen(rng), screen(rng), 0.05));
    } else if (k == 1) {  // far outside the guard band (2^16 pixels), in front
      p.push_back(at(2e6, screen(rng), 1));
    } else if (k < 8) {  // on a lattice of 1/8 pixel at depth 1: centres, edges, repeats
      p.push_back(at(eighth(rng) / 8.0, eighth(rng) / 8.0, 1));
    } else {
      p.push_back(at(screen(rng), screen(rng), depth(rng)));
    }
  }
  std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(p.size()) - 1);
  // Vertices in front of the near plane only: whole batches with no lane clipped, as in most
  // scenes.
  std::vector<std::uint32_t> in_front;
  for (std::uint32_t v = 0; v < p.size(); ++v)
    if (p[v].z() < 0.9) in_front.push_back(v);
  std::uniform_int_distribution<std::size_t> front(0, in_front.size() - 1);
  bool only_in_front = false;
  auto pick = [&] { return only_in_front ? in_front[front(rng)] : vertex(rng); };
  auto triangles = [&](int n) {
    std::vector<std::array<std::uint32_t, 3>> t;
    for (int i = 0; i < n; ++i) {
      std::array<std::uint32_t, 3> tri = {pick(), pick(), pick()};
      if (i % 23 == 0) tri[2] = tri[0];  // zero area
      t.push_back(tri);
    }
    // Collinear on the lattice, and one small triangle between pixel centres (no pixel).
    const auto base = static_cast<std::uint32_t>(p.size());
    for (const Vec3& q : {at(10, 10, 1), at(20, 20, 1), at(30, 30, 1), at(40.6, 40.6, 1),
                          at(40.9, 40.6, 1), at(40.6, 40.9, 1)})
      p.push_back(q);
    t.push_back({base, base + 1, base + 2});
    t.push_back({base + 3, base + 4, base + 5});
    t.push_back({base + 3, base + 5, base + 4});
    // A grid on pixel centres from the image's corner (X = 128: the planes' 128 − X is 0):
    // horizontal and vertical edges, both orientations.
    const auto grid = static_cast<std::uint32_t>(p.size());
    constexpr std::uint32_t kGrid = 6;
    for (std::uint32_t j = 0; j < kGrid; ++j)
      for (std::uint32_t i = 0; i < kGrid; ++i) p.push_back(at(0.5 + 3 * i, 0.5 + 2 * j, 1));
    for (std::uint32_t j = 0; j + 1 < kGrid; ++j)
      for (std::uint32_t i = 0; i + 1 < kGrid; ++i) {
        const std::uint32_t a = grid + j * kGrid + i, b = a + 1, c = a + kGrid, d = c + 1;
        t.push_back({a, b, c});
        t.push_back({b, d, c});
        t.push_back({a, c, b});
        t.push_back({b, c, d});
      }
    return t;
  };
  // Sizes off the batch width; each cull mode; Gouraud, flat, Phong; face normals (one vertex
  // per corner) and vertex normals; the last three with no vertex behind the near plane.
  const struct {
    int n;
    model::Shading shading;
    model::Cull cull;
    model::NormalSource normals;
  } objects[] = {
      {1001, model::Shading::gouraud, model::Cull::back, model::NormalSource::vertex},
      {517, model::Shading::flat, model::Cull::front, model::NormalSource::vertex},
      {733, model::Shading::phong, model::Cull::none, model::NormalSource::vertex},
      {5, model::Shading::gouraud, model::Cull::none, model::NormalSource::face},
      {258, model::Shading::phong, model::Cull::back, model::NormalSource::face},
      {1500, model::Shading::gouraud, model::Cull::none, model::NormalSource::vertex},
      {600, model::Shading::phong, model::Cull::back, model::NormalSource::vertex},
      {300, model::Shading::flat, model::Cull::none, model::NormalSource::vertex},
  };
  for (const auto& o : objects) {
    only_in_front = &o >= &objects[5];  // the last three
    auto t = triangles(o.n);
    model::Object object = mesh_object(p, std::move(t), o.shading);
    object.cull = o.cull;
    object.normals = o.normals;
    s.objects.push_back(std::move(object));
  }
  return s;
}

// The frame set up by `batch` (null: the scalar path alone), its vertices lit on `backend`;
// `poison` puts non-finite colours into the first draw's vertices.
detail::Frame set_up(const model::Scene& scene, const detail::Backend& backend,
                     detail::SetUpBatchFn batch, bool poison) {
  detail::Frame f = detail::prepare_frame(scene, Mode::accurate, nullptr);
  backend.light_vertices(f);
  if (poison) {
    auto& colours = f.draws[0].vertex_colors;
    for (std::size_t v = 3; v < colours.size(); v += 37)
      colours[v][v % 3] = v % 2 ? std::numeric_limits<float>::infinity()
                                : std::numeric_limits<float>::quiet_NaN();
    f.draws[0].colours_finite = false;
  }
  detail::setup_triangles(f, batch, nullptr);  // the vertices by the scalar formulas
  return f;
}

TEST(TriangleSetUp, BatchesGiveTheScalarPathsBitsOnEveryTarget) {
  const model::Scene scene = stress_scene();
  for (const Target target : supported_targets()) {
    const detail::Backend& backend = *detail::backend_for(target);
    for (const bool poison : {false, true}) {
      SCOPED_TRACE(std::string(target_name(target)) + (poison ? ", non-finite colours" : ""));
      const detail::Frame a = set_up(scene, backend, nullptr, poison);
      const detail::Frame b = set_up(scene, backend, backend.set_up_batch, poison);
      // The mesh reaches every branch.
      EXPECT_GT(a.counters.culled, 100u);
      EXPECT_GT(a.counters.zero_area, 50u);
      EXPECT_GT(a.counters.clipped, 100u);
      EXPECT_GT(a.counters.dropped, 100u);
      EXPECT_GT(a.counters.set_up, 500u);
      EXPECT_EQ(a.counters.triangles, b.counters.triangles);
      EXPECT_EQ(a.counters.culled, b.counters.culled);
      EXPECT_EQ(a.counters.zero_area, b.counters.zero_area);
      EXPECT_EQ(a.counters.clipped, b.counters.clipped);
      EXPECT_EQ(a.counters.dropped, b.counters.dropped);
      EXPECT_EQ(a.counters.set_up, b.counters.set_up);
      ASSERT_EQ(a.triangles.size(), b.triangles.size());
      ASSERT_EQ(a.attributes.size(), b.attributes.size());
      ASSERT_TRUE(a.tile_box == b.tile_box);
      std::size_t records = 0;
      for (std::size_t i = 0; i < a.triangles.size(); ++i) {
        if (a.tile_box[i][1] > a.tile_box[i][3]) continue;  // a gap: nothing written
        ++records;
        const detail::Triangle& ta = a.triangles[i];
        const detail::Triangle& tb = b.triangles[i];
        ASSERT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0)
            << "slot " << i << ", primitive " << ta.id << " / " << tb.id;
        const auto n = static_cast<std::size_t>(detail::attributes_per_triangle(a.draws[ta.draw]));
        ASSERT_EQ(std::memcmp(a.attributes.data() + ta.attr, b.attributes.data() + tb.attr,
                              n * sizeof(float)),
                  0)
            << "attributes of slot " << i << ", primitive " << ta.id;
      }
      EXPECT_EQ(records, a.counters.set_up);
    }
  }
}

// The per-draw flag the set-up's shortcut for finite Gouraud corners relies on: LightVertices
// sets it exactly when every vertex colour it wrote is finite — lights bright enough to
// overflow float at the lit vertices clear it, ordinary ones set it.
TEST(TriangleSetUp, LightVerticesFlagNonFiniteColours) {
  for (const Target target : supported_targets()) {
    SCOPED_TRACE(target_name(target));
    const detail::Backend& backend = *detail::backend_for(target);
    for (const bool overflow : {false, true}) {
      model::Scene scene = stress_scene();
      if (overflow) scene.lights[0].diffuse = {0.5, 0.5, 1e39};  // blue: Kd⊗Id beyond float
      detail::Frame f = detail::prepare_frame(scene, Mode::accurate, nullptr);
      backend.light_vertices(f);
      for (const detail::Draw& d : f.draws) {
        if (d.shading == model::Shading::phong) continue;
        bool finite = true;
        for (const auto& c : d.vertex_colors)
          for (const float v : c) finite = finite && std::isfinite(v);
        EXPECT_EQ(finite, !overflow);  // the scene does what it is made for
        EXPECT_EQ(d.colours_finite, finite);
      }
    }
  }
}

}  // namespace
}  // namespace shadeproof::fast::testing
