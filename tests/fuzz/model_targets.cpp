// Fuzz targets of the model's readers: scene.json, OBJ, OpenEXR and PNG (fuzz_targets.hpp).
// Each parses bytes in memory through the entry point its path version also uses; nothing
// is written. A scene's OBJ files are looked up beside the standard suite (read only).
#include "fuzz_targets.hpp"

#include "obj_load.hpp"  // reference/model/src: the OBJ reader behind the scene loader
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/png_io.hpp"
#include "shadeproof/model/scene_io.hpp"

namespace shadeproof::fuzz {
namespace {

// Every triangle addresses existing vertices, and per-vertex normals are parallel to the
// positions: what every renderer indexes without checking.
void check_mesh(const model::Mesh& mesh, const std::string& file) {
  for (const auto& triangle : mesh.triangles)
    for (const std::uint32_t v : triangle)
      if (v >= mesh.positions.size())
        throw std::logic_error(file + ": accepted a triangle with vertex index out of range");
  for (const auto* normals : {&mesh.file_normals, &mesh.analytic_normals})
    if (!normals->empty() && normals->size() != mesh.positions.size())
      throw std::logic_error(file + ": accepted normals not parallel to the positions");
}

// Every channel holds width·height values.
void check_image(const model::Image& image, const std::string& file) {
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.width <= 0 || image.height <= 0 || image.r.size() != n || image.g.size() != n ||
      image.b.size() != n || image.coverage.size() != n || image.depth.size() != n ||
      image.id.size() != n)
    throw std::logic_error(file + ": accepted an image whose channels are not width x height");
}

}  // namespace

int scene_json(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.json";
  accepted_or_refused(file, [&] {
    const model::Scene scene =
        model::parse_scene(as_bytes(data, size), file, SHADEPROOF_FUZZ_SCENE_DIR);
    for (const model::Object& object : scene.objects) check_mesh(object.mesh, file);
  });
  return 0;
}

int obj(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.obj";
  accepted_or_refused(file, [&] { check_mesh(model::detail::parse_obj(as_bytes(data, size), file).mesh, file); });
  return 0;
}

int exr(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.exr";
  accepted_or_refused(file, [&] { check_image(model::read_exr_bytes(as_bytes(data, size), file), file); });
  return 0;
}

int png(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.png";
  accepted_or_refused(file, [&] {
    check_image(model::read_png_bytes(as_bytes(data, size), file, model::PngEncoding::kSrgb), file);
  });
  return 0;
}

}  // namespace shadeproof::fuzz
