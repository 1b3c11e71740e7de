// Scene geometry in world space, in the scalar S: transformed positions, face normals and the
// per-vertex normals each object's `normals` asks for (docs/conventions.md, "Vectors at a
// surface point P").
#pragma once

#include "shadeproof/formulas/normals.hpp"
#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/formulas/vectors.hpp"
#include "shadeproof/model/scene.hpp"

#include <Eigen/LU>

#include <array>
#include <map>
#include <span>
#include <vector>

namespace shadeproof::reference {

using formulas::Vec3;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

template <class S>
struct WorldObject {
  std::vector<Vec3<S>> positions;     // world space, one per mesh vertex
  std::vector<Vec3<S>> face_normals;  // unit, one per triangle: the lecture's face normal
  std::vector<Vec3<S>> normals;       // unit, one per mesh vertex; empty for `face`
  // kind == sphere
  Vec3<S> center;
  S radius;
};

// p_world = M·p + t with the affine transform's entries converted exactly; the sums are
// written out so the order of rounding is fixed for every scalar.
template <class S>
Vec3<S> transform_point(const Mat3<S>& m, const Vec3<S>& t, const Vec3<S>& p) {
  Vec3<S> out;
  for (int i = 0; i < 3; ++i) out[i] = m(i, 0) * p[0] + m(i, 1) * p[1] + m(i, 2) * p[2] + t[i];
  return out;
}

template <class S>
Vec3<S> transform_vector(const Mat3<S>& m, const Vec3<S>& v) {
  Vec3<S> out;
  for (int i = 0; i < 3; ++i) out[i] = m(i, 0) * v[0] + m(i, 1) * v[1] + m(i, 2) * v[2];
  return out;
}

// The angle of a triangle at vertex p between the edges to q and r, θ = acos(û·v̂), in S.
template <class S>
S corner_angle(const Vec3<S>& p, const Vec3<S>& q, const Vec3<S>& r) {
  using std::acos;
  using std::max;
  using std::min;
  const Vec3<S> u = formulas::normalize(Vec3<S>(q - p));
  const Vec3<S> v = formulas::normalize(Vec3<S>(r - p));
  return acos(max(S(-1), min(S(1), formulas::dot(u, v))));
}

// Vertex normals n = Σnᵢ/|Σnᵢ| over the faces sharing a vertex *position* (compared by value
// in object space, so split vertices of a seam share their normal), weighted per
// `weighting`: average (unit face normals), area (the unnormalised cross products), angle
// (unit face normals times the face's angle at the vertex). Faces are summed in triangle
// order. A degenerate face (zero cross product) contributes nothing.
template <class S>
std::vector<Vec3<S>> vertex_normals(const model::Mesh& mesh, const std::vector<Vec3<S>>& world,
                                    model::VertexWeighting weighting) {
  std::map<std::array<double, 3>, std::size_t> group_of_position;
  std::vector<std::size_t> group(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto& p = mesh.positions[v];
    const std::array<double, 3> key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // −0 → +0
    group[v] = group_of_position.emplace(key, group_of_position.size()).first->second;
  }
  std::vector<std::vector<Vec3<S>>> contributions(group_of_position.size());
  for (const auto& tri : mesh.triangles) {
    const Vec3<S>& p0 = world[tri[0]];
    const Vec3<S>& p1 = world[tri[1]];
    const Vec3<S>& p2 = world[tri[2]];
    const Vec3<S> cross = formulas::face_normal_unnormalized(p0, p1, p2);
    if (cross.isZero(S(0))) continue;
    const Vec3<S> unit = formulas::face_normal(p0, p1, p2);
    for (int k = 0; k < 3; ++k) {
      Vec3<S> weighted;
      switch (weighting) {
        case model::VertexWeighting::average: weighted = unit; break;
        case model::VertexWeighting::area: weighted = cross; break;
        case model::VertexWeighting::angle:
          weighted = unit * corner_angle(world[tri[k]], world[tri[(k + 1) % 3]],
                                         world[tri[(k + 2) % 3]]);
          break;
      }
      contributions[group[tri[k]]].push_back(weighted);
    }
  }
  std::vector<Vec3<S>> per_group(contributions.size(), Vec3<S>::Zero());
  for (std::size_t g = 0; g < contributions.size(); ++g)
    if (!contributions[g].empty())
      per_group[g] = formulas::vertex_normal(std::span<const Vec3<S>>(contributions[g]));
  std::vector<Vec3<S>> normals(mesh.positions.size());
  for (std::size_t v = 0; v < normals.size(); ++v) normals[v] = per_group[group[v]];
  return normals;
}

// World-space geometry of one object. Normals given per vertex (file, analytic) are
// transformed by the inverse transpose of the upper 3×3 and renormalised.
template <class S>
WorldObject<S> make_world_object(const model::Object& object) {
  WorldObject<S> w;
  if (object.kind == model::ObjectKind::sphere) {
    w.center = formulas::from_double<S>(object.center);
    w.radius = formulas::from_double<S>(object.radius);
    return w;
  }
  Mat3<S> m;
  Vec3<S> t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = formulas::from_double<S>(object.transform(i, j));
    t[i] = formulas::from_double<S>(object.transform(i, 3));
  }
  const model::Mesh& mesh = object.mesh;
  w.positions.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions)
    w.positions.push_back(transform_point(m, t, formulas::from_double<S>(p)));
  w.face_normals.reserve(mesh.triangles.size());
  for (const auto& tri : mesh.triangles)
    w.face_normals.push_back(
        formulas::face_normal(w.positions[tri[0]], w.positions[tri[1]], w.positions[tri[2]]));

  const std::vector<model::Vec3>* given = nullptr;
  if (object.normals == model::NormalSource::file) given = &mesh.file_normals;
  if (object.normals == model::NormalSource::analytic) given = &mesh.analytic_normals;
  if (object.normals == model::NormalSource::vertex ||
      (given != nullptr && given->size() != mesh.positions.size())) {
    w.normals = vertex_normals(mesh, w.positions, object.vertex_weighting);
  } else if (given != nullptr) {
    const Mat3<S> inverse_transpose = m.inverse().transpose();
    w.normals.reserve(given->size());
    for (const auto& n : *given)
      w.normals.push_back(
          formulas::normalize(transform_vector(inverse_transpose, formulas::from_double<S>(n))));
  }
  return w;
}

}  // namespace shadeproof::reference
