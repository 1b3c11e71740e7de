// Generated meshes: counts, outward counter-clockwise winding, closedness, exact normals.
#include "shadeproof/model/primitives.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace shadeproof::model {
namespace {

Vec3 face_cross(const Mesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const Vec3& p0 = mesh.positions[t[0]];
  return (mesh.positions[t[1]] - p0).cross(mesh.positions[t[2]] - p0);
}

// Every triangle has non-zero area and its face normal agrees with the analytic normals of
// its three vertices (positive dot product: counter-clockwise seen from outside).
void expect_outward_and_non_degenerate(const Mesh& mesh) {
  ASSERT_EQ(mesh.analytic_normals.size(), mesh.positions.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (const auto v : t) ASSERT_LT(v, mesh.positions.size());
    const Vec3 n = face_cross(mesh, t);
    ASSERT_GT(n.norm(), 0.0) << "triangle " << i << " has zero area";
    for (const auto v : t)
      EXPECT_GT(n.normalized().dot(mesh.analytic_normals[v]), 0.0) << "triangle " << i;
  }
}

// Closed 2-manifold: every undirected edge is used by exactly two triangles, once in each
// direction (consistent orientation).
void expect_closed(const Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "→" << edge.second;
    const auto reverse = directed.find({edge.second, edge.first});
    ASSERT_NE(reverse, directed.end()) << "edge " << edge.first << "-" << edge.second
                                       << " is used by one triangle only";
    EXPECT_EQ(reverse->second, 1);
  }
}

void expect_unit_normals(const Mesh& mesh) {
  for (const Vec3& n : mesh.analytic_normals) EXPECT_NEAR(n.norm(), 1.0, 4e-16);
}

TEST(UvSphere, CountsWindingClosedness) {
  for (const auto& [stacks, slices] : {std::pair{2, 3}, std::pair{3, 4}, std::pair{16, 32}}) {
    const Mesh m = uv_sphere(2.0, stacks, slices);
    EXPECT_EQ(m.positions.size(), 2u + static_cast<std::size_t>(slices * (stacks - 1)));
    EXPECT_EQ(m.triangles.size(), 2u * static_cast<std::size_t>(slices * (stacks - 1)));
    expect_outward_and_non_degenerate(m);
    expect_closed(m);
    expect_unit_normals(m);
  }
}

TEST(UvSphere, VerticesOnTheSphereAndNormalIsDirection) {
  const Mesh m = uv_sphere(3.0, 8, 12);
  EXPECT_EQ(m.positions.front(), Vec3(0, 3, 0));
  EXPECT_EQ(m.positions.back(), Vec3(0, -3, 0));
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.positions[i].norm(), 3.0, 1e-15 * 3);
    EXPECT_NEAR((m.positions[i] / m.positions[i].norm() - m.analytic_normals[i]).norm(), 0.0,
                1e-15);
  }
  // stacks 8: the equator ring (i = 4) lies exactly in y = 0, and slice 3 of 12 exactly on +z.
  const Vec3& equator_z = m.positions[1 + 3 * 12 + 3];
  EXPECT_EQ(equator_z, Vec3(0, 0, 3));
}

TEST(Plane, CountsWindingAndExtent) {
  const Mesh m = plane(4.0, 6.0, 2, 3);
  EXPECT_EQ(m.positions.size(), 3u * 4u);
  EXPECT_EQ(m.triangles.size(), 2u * 2u * 3u);
  expect_outward_and_non_degenerate(m);
  for (const auto& t : m.triangles) EXPECT_GT(face_cross(m, t).y(), 0.0);
  for (const Vec3& n : m.analytic_normals) EXPECT_EQ(n, Vec3(0, 1, 0));
  Eigen::AlignedBox3d box;
  for (const Vec3& p : m.positions) box.extend(p);
  EXPECT_EQ(box.min(), Vec3(-2, 0, -3));
  EXPECT_EQ(box.max(), Vec3(2, 0, 3));
  // Total area 4·6, each triangle's doubled area summed.
  double area2 = 0;
  for (const auto& t : m.triangles) area2 += face_cross(m, t).norm();
  EXPECT_DOUBLE_EQ(area2 / 2, 24.0);
}

TEST(Cube, CountsWindingClosednessAndFaceNormals) {
  const Mesh m = cube(2.0);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.triangles.size(), 12u);
  expect_outward_and_non_degenerate(m);
  expect_unit_normals(m);
  for (const auto& t : m.triangles) {
    // The face normal is exactly the analytic normal of its vertices (split per face).
    const Vec3 n = face_cross(m, t).normalized();
    for (const auto v : t) EXPECT_EQ(n, m.analytic_normals[v]);
  }
  for (const Vec3& p : m.positions) EXPECT_EQ(p.cwiseAbs(), Vec3(1, 1, 1));
  // Split vertices: closedness holds on positions (welded), not on the split indices.
  Mesh welded = m;
  std::map<std::array<double, 3>, std::uint32_t> index_of;
  for (auto& t : welded.triangles)
    for (auto& v : t) {
      const Vec3& p = m.positions[v];
      v = index_of.emplace(std::array{p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(index_of.size()))
              .first->second;
    }
  EXPECT_EQ(index_of.size(), 8u);
  expect_closed(welded);
}

TEST(Torus, CountsWindingClosednessAndExactNormals) {
  const double R = 1.5, r = 0.5;
  const Mesh m = torus(R, r, 12, 8);
  EXPECT_EQ(m.positions.size(), 96u);
  EXPECT_EQ(m.triangles.size(), 192u);
  expect_outward_and_non_degenerate(m);
  expect_closed(m);
  expect_unit_normals(m);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    // The tube centre nearest p is R·(p.x, 0, p.z)/|(p.x, 0, p.z)|; n = (p − c)/r.
    const Vec3 c = R * Vec3(p.x(), 0, p.z()).normalized();
    EXPECT_NEAR((p - c).norm(), r, 1e-15);
    EXPECT_NEAR(((p - c) / r - m.analytic_normals[i]).norm(), 0.0, 1e-15);
  }
  EXPECT_EQ(m.positions[0], Vec3(2, 0, 0));  // φ = 0, θ = 0: exact
}

}  // namespace
}  // namespace shadeproof::model
