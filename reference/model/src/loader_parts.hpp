// The parts of the scene loader, one per section of scene.json (docs/scene-format.md).
// Private to the model library; each reads a validated section or throws InputError.
#pragma once

#include "json_field.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <string>
#include <vector>

namespace shadeproof::model::detail {

Camera read_camera(const JsonField& camera, const LoadOptions& options);
Environment read_environment(const JsonField& environment);
Light read_light(const JsonField& light);
// The "materials" object, in the order nlohmann iterates it (sorted by name).
std::vector<Material> read_materials(const JsonField& materials);
// Object i of "objects"; `base_dir` resolves OBJ paths, options.confine_dir confines them.
Object read_object(const JsonField& object, std::size_t index,
                   const std::vector<Material>& materials, const std::string& base_dir,
                   const LoadOptions& options, LoadStats& stats);
// An object's "transform": world = T·R·S·object, or an explicit affine matrix.
Mat4 read_transform(const JsonField& transform);

}  // namespace shadeproof::model::detail
