// The per-vertex transforms (fast/src/vertex_math.hpp): each target's SIMD kernels
// (vertices-inl.h) give the scalar formulas' bits — world positions, eye-relative vertices
// with unit normals, view-space projection and snapping — on inputs made to reach every
// branch: vertex counts that end in a partial vector (the scalar tail) or are shorter than
// one, values of every magnitude with zeros, infinities and NaN, zero and non-finite
// normals, and points behind, on and just in front of the near plane, off the guard band,
// and at depth 0.
#include "backend.hpp"
#include "frame.hpp"
#include "vertex_math.hpp"

#include "shadeproof/fast/fast_renderer.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace shadeproof::fast::testing {
namespace {

using model::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bit for bit (so −0 ≠ +0, and a NaN equals only the same NaN).
bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 24) == 0; }

// Every field bit for bit.
bool same_projection(const detail::ProjectedVertex& a, const detail::ProjectedVertex& b) {
  return std::memcmp(&a.x, &b.x, 8) == 0 && std::memcmp(&a.y, &b.y, 8) == 0 &&
         std::memcmp(&a.w, &b.w, 8) == 0 && a.X == b.X && a.Y == b.Y && a.behind == b.behind &&
         a.outside == b.outside;
}

// Random vectors of mixed magnitudes, every few a special component.
std::vector<Vec3> mixed_vectors(std::size_t n, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30), special(0, 40);
  const double specials[] = {0.0, -0.0, kInf, -kInf, kNaN, 1e-310, 1e200, -1e200};
  std::vector<Vec3> v(n);
  for (Vec3& x : v)
    for (int k = 0; k < 3; ++k) {
      const int s = special(rng);
      x[k] = s < 8 ? specials[s] : std::ldexp(unit(rng), exponent(rng));
    }
  return v;
}

// The counts tried: below one vector of any target, whole vectors, and partial last vectors.
constexpr std::size_t kCounts[] = {0, 1, 3, 7, 8, 9, 16, 17, 1000, 1003};

TEST(VertexKernels, WorldPositionsGiveTheScalarBitsOnEveryTarget) {
  const std::vector<Vec3> in = mixed_vectors(1003, 1);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> entry(-3, 3);
  detail::AffineRows a;
  for (auto& row : a.m)
    for (double& m : row) m = entry(rng);
  a.m[1][2] = -0.0;  // a zero product's sign reaches the sum
  for (const Target target : supported_targets()) {
    SCOPED_TRACE(target_name(target));
    const detail::Backend& backend = *detail::backend_for(target);
    for (const std::size_t n : kCounts) {
      std::vector<Vec3> out(n, Vec3(7, 7, 7));
      backend.vertices.world_positions(a, in.data(), n, out.data());
      for (std::size_t v = 0; v < n; ++v)
        ASSERT_TRUE(same_bits(out[v], detail::world_position(a, in[v])))
            << "vertex " << v << " of " << n << ": " << out[v].transpose() << " vs "
            << detail::world_position(a, in[v]).transpose();
    }
  }
}

TEST(VertexKernels, WorldVerticesGiveTheScalarBitsOnEveryTarget) {
  const std::vector<Vec3> positions = mixed_vectors(1003, 3);
  std::vector<Vec3> normals = mixed_vectors(1003, 4);
  for (std::size_t v = 0; v < normals.size(); v += 13) normals[v] = Vec3::Zero();  // |v|² = 0
  for (std::size_t v = 5; v < normals.size(); v += 29) normals[v] = Vec3(1e-200, 0, -1e-200);
  const Vec3 eye(0.25, -3, 1e3);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> entry(-2, 2);
  detail::LinearRows l;
  for (auto& row : l.m)
    for (double& m : row) m = entry(rng);
  std::size_t zero = 0, nonfinite = 0;
  for (const Target target : supported_targets()) {
    SCOPED_TRACE(target_name(target));
    const detail::Backend& backend = *detail::backend_for(target);
    for (const std::size_t n : kCounts) {
      std::vector<detail::WorldVertex> out(n, {Vec3(7, 7, 7), Vec3(7, 7, 7)});
      backend.vertices.world_vertices(l, eye, positions.data(), normals.data(), n, out.data());
      for (std::size_t v = 0; v < n; ++v) {
        const Vec3 p = positions[v] - eye, u = detail::unit_normal(l, normals[v]);
        ASSERT_TRUE(same_bits(out[v].p, p)) << "vertex " << v << " of " << n;
        ASSERT_TRUE(same_bits(out[v].n, u))
            << "normal " << v << " of " << n << ": " << out[v].n.transpose() << " vs "
            << u.transpose();
        zero += u == Vec3::Zero();
        nonfinite += !u.allFinite();
      }
    }
  }
  EXPECT_GT(zero, 10u);  // the inputs reach both sides of |v|² > 0
  EXPECT_GT(nonfinite, 10u);
}

TEST(VertexKernels, ProjectionGivesTheScalarBitsOnEveryTarget) {
  detail::Frame f;
  f.width = 1920;
  f.height = 1080;
  f.eye = Vec3(0.5, -1, 4);
  f.forward = Vec3(0.1, 0.2, -1).normalized();
  f.right = f.forward.cross(Vec3(0, 1, 0)).normalized();
  f.up = f.right.cross(f.forward);
  f.tan_half_fov = std::tan(0.35);
  f.aspect = 1920.0 / 1080.0;
  f.clip_near = 0.1;
  // Points by their view coordinates (x, y at ±1.5 of the frustum's half extents, w from
  // behind the eye to far), then the specials: the near plane itself and its neighbours,
  // w = 0, the guard band's edge, and non-finite positions.
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> across(-1.5, 1.5), depth(-1, 30);
  std::vector<Vec3> in;
  auto world = [&](double x, double y, double w) {
    return Vec3(f.eye + x * f.right + y * f.up + w * f.forward);
  };
  for (int i = 0; i < 1003; ++i) {
    const double w = depth(rng);
    const int k = i % 11;
    if (k == 0) {
      in.push_back(world(across(rng), across(rng), f.clip_near * (1 + (i % 3 - 1) * 1e-15)));
    } else if (k == 1) {
      in.push_back(world(across(rng), across(rng), 0));
    } else if (k == 2) {  // ~2¹⁵ to 2¹⁷ pixels off: either side of the guard band (2¹⁶)
      in.push_back(world(across(rng) * 100 * w * f.tan_half_fov * f.aspect, 0, w));
    } else if (k == 3) {
      in.push_back(Vec3(i % 2 ? kNaN : kInf, 0, -kInf));
    } else if (k == 4) {  // snapped to 2²⁴ − 1, 2²⁴ or −2²⁴ (1/256 pixel) at depth 2: the edge
      const double edge = (i / 11) % 3 == 2 ? -65536.0 : (i / 11) % 3 ? 65535.996 : 65536.001;
      const double ta = f.tan_half_fov * f.aspect;
      if (i % 2)
        in.push_back(world((2 * edge / f.width - 1) * 2 * ta, 0, 2));
      else
        in.push_back(world(0, (1 - 2 * edge / f.height) * 2 * f.tan_half_fov, 2));
    } else {
      in.push_back(world(across(rng) * w * f.tan_half_fov * f.aspect,
                         across(rng) * w * f.tan_half_fov, w));
    }
  }
  std::size_t behind = 0, outside = 0, snapped = 0, edge = 0;
  for (const Target target : supported_targets()) {
    SCOPED_TRACE(target_name(target));
    const detail::Backend& backend = *detail::backend_for(target);
    for (const std::size_t n : kCounts) {
      std::vector<detail::ProjectedVertex> out(n);
      for (auto& p : out) p = {7, 7, 7, 7, 7, true, true};
      const bool any_behind = backend.vertices.project(f, in.data(), n, out.data());
      bool expected_any = false;
      for (std::size_t v = 0; v < n; ++v) {
        const detail::ProjectedVertex e = detail::project_vertex(f, in[v]);
        const detail::ProjectedVertex& p = out[v];
        ASSERT_TRUE(same_projection(p, e))
            << "vertex " << v << " of " << n << ": w = " << p.w << " / " << e.w << ", X = " << p.X
            << " / " << e.X << ", Y = " << p.Y << " / " << e.Y << ", behind " << p.behind
            << " / " << e.behind << ", outside " << p.outside << " / " << e.outside;
        expected_any = expected_any || e.behind;
        behind += e.behind;
        edge += !e.behind && (std::abs(e.X) == (1 << 24) - 1 || std::abs(e.Y) == (1 << 24) - 1);
        outside += e.outside;
        snapped += !e.behind && !e.outside;
      }
      EXPECT_EQ(any_behind, expected_any) << n << " vertices";
    }
  }
  // The inputs reach every outcome.
  EXPECT_GT(behind, 100u);
  EXPECT_GT(outside, 100u);
  EXPECT_GT(snapped, 1000u);
  EXPECT_GT(edge, 20u);  // the last snapped position inside the guard band
}

// The frame's stages with the kernels give what they give with the scalar formulas: the
// world vertices and positions of prepare_frame and the projected vertices of the set-up.
TEST(VertexKernels, FrameStagesGiveTheScalarPathsBits) {
  model::Scene s;
  s.camera.eye = {0.3, 0.2, 3};
  s.camera.target = {0, 0, 0};
  s.camera.width = 160;
  s.camera.height = 90;
  s.materials.emplace_back();
  model::Light light;
  light.position = {1, 2, 3};
  s.lights.push_back(light);
  model::Object o;
  o.name = "grid";
  o.shading = model::Shading::gouraud;
  o.normals = model::NormalSource::file;
  o.transform(0, 0) = 1.3;
  o.transform(0, 1) = 0.2;
  o.transform(1, 2) = -0.4;
  o.transform(2, 3) = 0.7;
  const int nx = 30, ny = 17;
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x) {
      o.mesh.positions.push_back({x / 10.0 - 1.5, y / 10.0 - 0.8, 0.3 * std::sin(x * y)});
      o.mesh.file_normals.push_back({std::sin(0.3 * x), std::cos(0.2 * y), 1.0 + (x % 3)});
    }
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
      o.mesh.triangles.push_back({at(x, y), at(x + 1, y), at(x, y + 1)});
      o.mesh.triangles.push_back({at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)});
    }
  s.objects.push_back(o);
  auto unlit = [](detail::Frame& f) {  // the set-up reads the Gouraud colours, not lit here
    for (detail::Draw& d : f.draws) {
      d.vertex_colors.assign(d.vertices.size(), {0, 0, 0});
      d.colours_finite = true;
    }
  };
  detail::Frame scalar = detail::prepare_frame(s, Mode::accurate, nullptr);
  unlit(scalar);
  detail::setup_triangles(scalar, nullptr, nullptr);
  for (const Target target : supported_targets()) {
    SCOPED_TRACE(target_name(target));
    const detail::Backend& backend = *detail::backend_for(target);
    detail::Frame f = detail::prepare_frame(s, Mode::accurate, &backend.vertices);
    unlit(f);
    detail::setup_triangles(f, nullptr, &backend.vertices);
    const detail::Draw &a = f.draws[0], &b = scalar.draws[0];
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t v = 0; v < a.positions.size(); ++v) {
      ASSERT_TRUE(same_bits(a.positions[v], b.positions[v])) << "position " << v;
      ASSERT_TRUE(same_bits(a.vertices[v].p, b.vertices[v].p)) << "vertex " << v;
      ASSERT_TRUE(same_bits(a.vertices[v].n, b.vertices[v].n)) << "normal " << v;
    }
    ASSERT_EQ(f.projected.size(), b.positions.size());
    ASSERT_EQ(f.projected.size(), scalar.projected.size());
    for (std::size_t v = 0; v < f.projected.size(); ++v) {
      ASSERT_TRUE(same_projection(f.projected[v], scalar.projected[v])) << "projected vertex " << v;
    }
    EXPECT_EQ(f.counters.set_up, scalar.counters.set_up);
    EXPECT_GT(f.counters.set_up, 500u);  // the grid is on screen
  }
}

}  // namespace
}  // namespace shadeproof::fast::testing
