// World-space positions and normals of a mesh object (docs/conventions.md, "Vectors at a
// surface point"): positions by the transform, normals by the inverse transpose of its upper
// 3×3, vertex normals n = Σnᵢ/|Σnᵢ| over the faces sharing the vertex position.
#include "shadeproof/model/world_mesh.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <map>

namespace shadeproof::model {
namespace {


// Exact position key: faces share a vertex when their positions are bit-identical.
struct PositionLess {
  bool operator()(const Vec3& a, const Vec3& b) const {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
  }
};

Vec3 normalized_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : Vec3::Zero();
}

// Angle of the triangle at corner a (between a→b and a→c), by atan2 of |cross| and dot
// (accurate at every angle, unlike acos of the dot product near 0 and π).
double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

Vec3 face_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  return normalized_or_zero((p1 - p0).cross(p2 - p0));
}

WorldMesh world_mesh(const Object& object) {
  WorldMesh out;
  const auto& mesh = object.mesh;
  const Eigen::Matrix3d linear = object.transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d offset = object.transform.topRightCorner<3, 1>();
  const Eigen::Matrix3d normal_matrix = linear.inverse().transpose();
  out.positions.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) out.positions.push_back(linear * p + offset);
  out.triangles = mesh.triangles;

  const std::vector<Vec3>* given = nullptr;
  switch (object.normals) {
    case NormalSource::face: return out;
    case NormalSource::file: given = &mesh.file_normals; break;
    case NormalSource::analytic: given = &mesh.analytic_normals; break;
    case NormalSource::vertex: break;
  }
  out.corner_normals.reserve(out.triangles.size());
  if (given != nullptr) {
    for (const auto& t : out.triangles) {
      std::array<Vec3, 3> n;
      for (int k = 0; k < 3; ++k) n[k] = normalized_or_zero(normal_matrix * (*given)[t[k]]);
      out.corner_normals.push_back(n);
    }
    return out;
  }
  // Vertex normals from the world-space faces sharing each position.
  std::map<Vec3, Vec3, PositionLess> sums;
  for (const auto& t : out.triangles) {
    const Vec3& p0 = out.positions[t[0]];
    const Vec3& p1 = out.positions[t[1]];
    const Vec3& p2 = out.positions[t[2]];
    const Vec3 cross = (p1 - p0).cross(p2 - p0);
    const Vec3 unit = normalized_or_zero(cross);
    const std::array<Vec3, 3> p = {p0, p1, p2};
    for (int k = 0; k < 3; ++k) {
      Vec3 w = unit;
      if (object.vertex_weighting == VertexWeighting::area) w = cross;
      if (object.vertex_weighting == VertexWeighting::angle)
        w = unit * corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
      auto [it, inserted] = sums.try_emplace(p[k], Vec3::Zero());
      it->second += w;
    }
  }
  for (const auto& t : out.triangles) {
    std::array<Vec3, 3> n;
    for (int k = 0; k < 3; ++k) n[k] = normalized_or_zero(sums.at(out.positions[t[k]]));
    out.corner_normals.push_back(n);
  }
  return out;
}

}  // namespace shadeproof::model
