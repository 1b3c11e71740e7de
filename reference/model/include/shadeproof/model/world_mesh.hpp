// A mesh object in world space as the external backends (POV-Ray, Mesa) receive it: positions
// transformed, one normal per corner (the object's `normals` source, docs/conventions.md),
// computed in double. The reference and the fast path compute their own, at their precision.
#pragma once

#include "shadeproof/model/scene.hpp"

#include <array>
#include <vector>

namespace shadeproof::model {

struct WorldMesh {
  std::vector<Vec3> positions;                    // world space
  std::vector<std::array<std::uint32_t, 3>> triangles;   // as in the object
  // Per-corner unit normals (3 per triangle), empty for face normals.
  std::vector<std::array<Vec3, 3>> corner_normals;
};

WorldMesh world_mesh(const model::Object& object);

// The lecture's face normal n = (p1 − p0)×(p2 − p0)/|…| (zero for a degenerate triangle).
Vec3 face_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2);

}  // namespace shadeproof::model
