// The lecture's vertex normal n = Σnᵢ/|Σnᵢ| over the faces sharing a vertex position,
// computed in world space. Weights: `average` unit face normals; `area` the unnormalised
// cross products (|·| = twice the face area); `angle` unit face normals times the face's
// angle at the vertex.
#include "frame.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>

namespace shadeproof::fast::detail {
namespace {

using model::Vec3;

// The angle between edges a and b, atan2(|a×b|, a·b): accurate also for angles near 0 and π,
// where acos of the normalised dot product loses half its digits.
double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

std::vector<Vec3> vertex_normals(const std::vector<Vec3>& world_positions,
                                 const model::Mesh& mesh, model::VertexWeighting weighting) {
  // Vertices with equal object-space positions share their faces (an OBJ may split a
  // vertex for its normals or texture coordinates).
  auto less = [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::map<Vec3, std::uint32_t, decltype(less)> first_at(less);
  std::vector<std::uint32_t> group(mesh.positions.size());
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v)
    group[v] = first_at.emplace(mesh.positions[v], v).first->second;

  std::vector<Vec3> sum(mesh.positions.size(), Vec3::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3& p0 = world_positions[t[0]];
    const Vec3& p1 = world_positions[t[1]];
    const Vec3& p2 = world_positions[t[2]];
    const Vec3 cross = (p1 - p0).cross(p2 - p0);
    const double length = cross.norm();
    if (length == 0) continue;  // a degenerate face has no normal and no weight
    const Vec3 unit = cross / length;
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = world_positions[t[c]];
      double weight = 1;
      if (weighting == model::VertexWeighting::area) {
        weight = length;
      } else if (weighting == model::VertexWeighting::angle) {
        weight = angle_between(world_positions[t[(c + 1) % 3]] - p,
                               world_positions[t[(c + 2) % 3]] - p);
      }
      sum[group[t[c]]] += weight * unit;
    }
  }
  std::vector<Vec3> normals(mesh.positions.size());
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const Vec3& s = sum[group[v]];
    const double length = s.norm();
    normals[v] = length > 0 ? Vec3(s / length) : Vec3(0, 0, 0);
  }
  return normals;
}

}  // namespace shadeproof::fast::detail
