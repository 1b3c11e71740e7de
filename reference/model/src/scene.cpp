// The scene model's free functions (scene.hpp).
#include "shadeproof/model/scene.hpp"

namespace shadeproof::model {

std::uint32_t primitive_count(const Scene& scene) {
  std::uint32_t count = 0;
  for (const Object& object : scene.objects)
    count += object.kind == ObjectKind::sphere
                 ? 1u
                 : static_cast<std::uint32_t>(object.mesh.triangles.size());
  return count;
}

std::uint32_t first_primitive_id(const Scene& scene, std::size_t object_index) {
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < object_index && i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    id += object.kind == ObjectKind::sphere
              ? 1u
              : static_cast<std::uint32_t>(object.mesh.triangles.size());
  }
  return id;
}

bool needs_raycast(const Scene& scene) {
  if (scene.trace) return true;
  for (const Object& object : scene.objects)
    if (object.kind == ObjectKind::sphere) return true;
  return false;
}

Scene rounded_to_float32(const Scene& scene) { return scene; }

}  // namespace shadeproof::model
