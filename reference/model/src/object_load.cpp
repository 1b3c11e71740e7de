// The "objects" entries of scene.json and their shapes (docs/scene-format.md#objects).
#include "loader_parts.hpp"
#include "obj_load.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/primitives.hpp"

#include <filesystem>

namespace shadeproof::model::detail {

namespace {

enum class ShapeType { obj, uv_sphere, plane, cube, torus, sphere };
constexpr std::array<const char*, 6> kShapeTypes = {"obj",   "uv_sphere", "plane",
                                                    "cube",  "torus",     "sphere"};

// [a, b] with both > 0 (plane size) or both integers >= 1 (plane divisions).
std::array<double, 2> positive_pair(const JsonField& field) {
  if (!field.value().is_array() || field.value().size() != 2)
    field.fail("expected an array of 2 numbers");
  return {field.element(0).positive(), field.element(1).positive()};
}
std::array<int, 2> count_pair(const JsonField& field) {
  if (!field.value().is_array() || field.value().size() != 2)
    field.fail("expected an array of 2 integers");
  return {field.element(0).integer(1, 1 << 16), field.element(1).integer(1, 1 << 16)};
}

int integer_or(const JsonField& object, std::string_view key, int lo, int hi, int fallback) {
  const auto field = object.find(key);
  return field ? field->integer(lo, hi) : fallback;
}
double positive_or(const JsonField& object, std::string_view key, double fallback) {
  const auto field = object.find(key);
  return field ? field->positive() : fallback;
}

// Whether "shape" is an object whose "type" is the string `name`; anything else (a number,
// null, no type at all) is not, and read_shape refuses it with its pointer.
bool shape_type_is(const JsonField& shape, std::string_view name) {
  const auto type = shape.value().is_object() ? shape.find("type") : std::nullopt;
  return type && type->value().is_string() && type->value().get_ref<const std::string&>() == name;
}

// Upper bounds on tessellation counts keep a typo from asking for 10¹⁸ triangles; the
// scene's triangle budget (kMaxSceneTriangles) bounds their products.
constexpr int kMaxSegments = 1 << 16;

// The scene's triangle budget and what the shapes read so far used of it.
struct Budget {
  std::uint64_t max_triangles;
  LoadStats& stats;
  std::uint64_t left() const { return max_triangles - stats.triangles; }
};

// Counts `count` more triangles against the scene's budget before they are generated.
void reserve_triangles(const JsonField& shape, const Budget& budget, std::uint64_t count) {
  if (count > budget.left())
    shape.fail("would make " + std::to_string(count) + " triangles, over the scene's budget of " +
               std::to_string(budget.max_triangles) + " (" +
               std::to_string(budget.stats.triangles) + " used before this shape)");
  budget.stats.triangles += count;
}

std::uint64_t twice(std::uint64_t a, std::uint64_t b) { return 2 * a * b; }

// Fills object.mesh (or the analytic sphere) from "shape"; returns its type.
ShapeType read_shape(const JsonField& field, Object& object, const std::string& base_dir,
                     bool want_file_normals, const JsonField& normals_field,
                     const LoadOptions& options, const Budget& budget) {
  LoadStats& stats = budget.stats;
  if (!field.value().is_object()) field.fail("expected an object, got " + json_kind(field.value()));
  const auto type = static_cast<ShapeType>(field.required("type").choice(
      {kShapeTypes[0], kShapeTypes[1], kShapeTypes[2], kShapeTypes[3], kShapeTypes[4], kShapeTypes[5]}));
  switch (type) {
    case ShapeType::obj: {
      field.expect_object({"type", "path"});
      const JsonField path_field = field.required("path");
      const std::string relative = path_field.string();
      const std::string path = (std::filesystem::path(base_dir) / relative).string();
      if (!options.confine_dir.empty() && !is_within(path, options.confine_dir))
        path_field.fail("OBJ file '" + path + "' is outside " + options.confine_dir +
                        " (paths are confined to it; docs/scene-format.md#obj-paths)");
      if (const std::string problem = obj_file_problem(path); !problem.empty())
        path_field.fail("cannot read OBJ file '" + path + "': " + problem);
      stats.files.push_back(path);
      ObjMesh obj = load_obj(path, budget.left());
      stats.triangles += obj.mesh.triangles.size();
      if (want_file_normals && obj.first_line_without_normals != 0)
        normals_field.fail("\"file\" needs a normal on every face vertex, but '" + path +
                           "' line " + std::to_string(obj.first_line_without_normals) +
                           " has a vertex without one");
      object.mesh = std::move(obj.mesh);
      stats.zero_area_triangles += obj.zero_area_triangles;
      object.source = "obj:" + relative;
      return type;
    }
    case ShapeType::uv_sphere: {
      field.expect_object({"type", "radius", "stacks", "slices"});
      const double radius = positive_or(field, "radius", 1.0);
      const int stacks = integer_or(field, "stacks", 2, kMaxSegments, 16);
      const int slices = integer_or(field, "slices", 3, kMaxSegments, 32);
      reserve_triangles(field, budget, twice(static_cast<std::uint64_t>(slices),
                                            static_cast<std::uint64_t>(stacks) - 1));
      object.mesh = uv_sphere(radius, stacks, slices);
      break;
    }
    case ShapeType::plane: {
      field.expect_object({"type", "size", "divisions"});
      const auto size = field.has("size") ? positive_pair(field.required("size"))
                                          : std::array<double, 2>{1, 1};
      const auto div = field.has("divisions") ? count_pair(field.required("divisions"))
                                              : std::array<int, 2>{1, 1};
      reserve_triangles(field, budget, twice(static_cast<std::uint64_t>(div[0]),
                                            static_cast<std::uint64_t>(div[1])));
      object.mesh = plane(size[0], size[1], div[0], div[1]);
      break;
    }
    case ShapeType::cube:
      field.expect_object({"type", "size"});
      reserve_triangles(field, budget, 12);
      object.mesh = cube(positive_or(field, "size", 1.0));
      break;
    case ShapeType::torus: {
      field.expect_object({"type", "major_radius", "minor_radius", "major_segments",
                           "minor_segments"});
      const double major = positive_or(field, "major_radius", 1.0);
      double minor = 0.25;
      if (const auto m = field.find("minor_radius"))
        minor = m->number_in(0, true, major, true);
      else if (!(minor < major))
        field.fail("the default minor_radius 0.25 must be < major_radius (" +
                   format_number(major) + "): give minor_radius");
      const int major_segments = integer_or(field, "major_segments", 3, kMaxSegments, 48);
      const int minor_segments = integer_or(field, "minor_segments", 3, kMaxSegments, 24);
      reserve_triangles(field, budget, twice(static_cast<std::uint64_t>(major_segments),
                                            static_cast<std::uint64_t>(minor_segments)));
      object.mesh = torus(major, minor, major_segments, minor_segments);
      break;
    }
    case ShapeType::sphere:
      field.expect_object({"type", "center", "radius"});
      object.kind = ObjectKind::sphere;
      object.center = field.required("center").vec3();
      object.radius = field.required("radius").positive();
      break;
  }
  object.source = kShapeTypes[static_cast<std::size_t>(type)];
  return type;
}

}  // namespace

Object read_object(const JsonField& field, std::size_t index,
                   const std::vector<Material>& materials, const std::string& base_dir,
                   const LoadOptions& options, LoadStats& stats) {
  field.expect_object({"name", "shape", "material", "transform", "shading", "normals",
                       "vertex_weighting", "interpolation", "cull"});
  Object object;
  object.name = field.has("name") ? field.required("name").string() : "object" + std::to_string(index);

  const JsonField material = field.required("material");
  const std::string material_name = material.string();
  object.material = -1;
  for (std::size_t m = 0; m < materials.size(); ++m)
    if (materials[m].name == material_name) object.material = static_cast<int>(m);
  if (object.material < 0) material.fail("material '" + material_name + "' is not defined");

  object.shading = choice_or(field, "shading", {"flat", "gouraud", "phong"}, object.shading);
  object.normals = choice_or(field, "normals", {"face", "vertex", "file", "analytic"}, object.normals);
  object.vertex_weighting =
      choice_or(field, "vertex_weighting", {"average", "area", "angle"}, object.vertex_weighting);
  object.interpolation =
      choice_or(field, "interpolation", {"perspective", "screen"}, object.interpolation);
  object.cull = choice_or(field, "cull", {"none", "back", "front"}, object.cull);

  // The type is looked at first so that a request the shape cannot satisfy is refused
  // before an OBJ file is read.
  const JsonField shape = field.required("shape");
  const bool is_obj = shape_type_is(shape, "obj");
  const bool is_sphere = shape_type_is(shape, "sphere");
  const JsonField normals = field.has("normals") ? field.required("normals") : field;
  if (object.normals == NormalSource::analytic && is_obj)
    normals.fail("\"analytic\" needs a generated shape or an analytic sphere (an OBJ has no "
                 "analytic normals)");
  if (object.normals == NormalSource::file && !is_obj)
    normals.fail("\"file\" needs an \"obj\" shape with normals");

  read_shape(shape, object, base_dir, object.normals == NormalSource::file, normals, options,
             Budget{std::min(options.max_triangles, kMaxSceneTriangles), stats});

  if (object.kind == ObjectKind::sphere || is_sphere) {
    if (const auto t = field.find("transform"))
      t->fail("not allowed for an analytic sphere (give its center and radius in world space)");
    if (object.shading != Shading::phong)
      field.required("shading").fail("an analytic sphere is shaded per pixel: must be \"phong\"");
    if (field.has("normals") && object.normals != NormalSource::analytic)
      normals.fail("an analytic sphere has analytic normals only: must be \"analytic\" or absent");
    object.normals = NormalSource::analytic;
  } else if (const auto t = field.find("transform")) {
    object.transform = read_transform(*t);
  }
  return object;
}

}  // namespace shadeproof::model::detail
