// The parts of the scene loader, one per section of scene.json (docs/scene-format.md).
// Private to the model library; each reads a validated section or throws InputError.
#pragma once

#include "json_field.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <string>
#include <vector>

namespace shadeproof::model::detail {

// v/|v|, computed scale-safely: v is first divided by its largest |component| (exactly, for
// the axis-aligned vectors scenes mostly hold), so that components of 1e-300 or 1e300 neither
// underflow nor overflow when squared. v must not be zero.
inline Vec3 unit_vector(const Vec3& v) {
  const Vec3 w = v / v.cwiseAbs().maxCoeff();
  return w / w.norm();
}

Camera read_camera(const JsonField& camera, const LoadOptions& options);
Environment read_environment(const JsonField& environment);
Light read_light(const JsonField& light);
// The "materials" object, in the order nlohmann iterates it (sorted by name).
std::vector<Material> read_materials(const JsonField& materials);
// Object i of "objects"; `base_dir` resolves OBJ paths, options.confine_dir confines them. Its
// triangles are counted in stats.triangles, refused past options.max_triangles in all (at
// most kMaxSceneTriangles).
Object read_object(const JsonField& object, std::size_t index,
                   const std::vector<Material>& materials, const std::string& base_dir,
                   const LoadOptions& options, LoadStats& stats);
// An object's "transform": world = T·R·S·object, or an explicit affine matrix.
Mat4 read_transform(const JsonField& transform);

}  // namespace shadeproof::model::detail
