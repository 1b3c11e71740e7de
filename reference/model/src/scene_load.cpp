// scene.json → Scene (scene_io.hpp): the top level, the camera and the environment.
#include "loader_parts.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/json_read.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shadeproof::model {

namespace detail {

Camera read_camera(const JsonField& field, const LoadOptions& options) {
  field.expect_object({"eye", "target", "up", "fov_y", "width", "height", "near", "far"});
  Camera camera;
  camera.eye = field.required("eye").vec3();
  camera.target = field.required("target").vec3();
  camera.up = field.required("up").vec3();
  camera.fov_y_deg = field.required("fov_y").number_in(0, true, 180, true);
  camera.width = field.required("width").integer(1, 16384);
  camera.height = field.required("height").integer(1, 16384);
  if (const auto near = field.find("near")) camera.near_plane = near->positive();
  if (const auto far = field.find("far")) {
    camera.far_plane = far->number();
    if (!(camera.far_plane > camera.near_plane))
      far->fail("must be > near (" + format_number(camera.near_plane) + "), got " +
                format_number(camera.far_plane));
  } else if (!(camera.far_plane > camera.near_plane)) {
    field.required("near").fail("must be < far (default " + format_number(camera.far_plane) +
                                "), got " + format_number(camera.near_plane));
  }

  const Vec3 forward = camera.target - camera.eye;
  if (forward == Vec3::Zero()) field.required("target").fail("must differ from eye");
  // A float32 backend sees the camera rounded: there eye and target must differ too.
  if (forward.cast<float>() == Eigen::Vector3f::Zero() ||
      camera.target.cast<float>() == camera.eye.cast<float>())
    field.required("target").fail("must differ from eye also in float32 (the fast path's "
                                  "precision)");
  if (camera.up == Vec3::Zero()) field.required("up").fail("must not be zero");
  // Parallel: sin of the angle between up and forward below 1e-9. The camera basis
  // right = forward × up / |forward × up| loses about log10(1/sin) digits, so a nearly
  // parallel up would leave it meaningless well before it became exactly parallel. Both are
  // made unit scale-safely first, so [0, 1e-300, 0] is an up like any other; up is kept unit
  // (only its direction means anything), which a float32 backend can represent.
  const Vec3 f = unit_vector(forward);
  camera.up = unit_vector(camera.up);
  if (!(f.cross(camera.up).norm() > 1e-9))
    field.required("up").fail("must not be parallel to the view direction (target - eye)");

  const auto pixels =
      static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height);
  if (pixels > options.max_pixels)
    field.fail("width x height = " + std::to_string(pixels) + " pixels exceeds the budget of " +
               std::to_string(options.max_pixels));
  return camera;
}

Environment read_environment(const JsonField& field) {
  if (!field.value().is_object()) field.fail("expected an object, got " + json_kind(field.value()));
  Environment env;
  const int kind = field.required("type").choice({"none", "sky"});
  if (kind == 0) {
    field.expect_object({"type"});
    return env;
  }
  field.expect_object({"type", "zenith", "horizon", "ground", "checker", "checker_cells"});
  env.kind = EnvironmentKind::sky;
  env.zenith = color_or(field, "zenith", env.zenith);
  env.horizon = color_or(field, "horizon", env.horizon);
  env.ground = color_or(field, "ground", env.ground);
  env.checker = color_or(field, "checker", env.checker);
  if (const auto cells = field.find("checker_cells")) env.checker_cells = cells->integer(0, 1 << 20);
  return env;
}

Scene read_scene(const JsonField& root, const std::string& path, const std::string& base_dir,
                 const LoadOptions& options, LoadStats& stats) {
  root.expect_object({"name", "camera", "background", "ambient", "viewer", "two_sided", "trace",
                      "max_trace_depth", "environment", "lights", "materials", "objects"});
  Scene scene;
  scene.path = path;
  scene.name = root.has("name") ? root.required("name").string()
                                : std::filesystem::path(path).stem().string();
  scene.camera = read_camera(root.required("camera"), options);
  scene.background = color_or(root, "background", scene.background);
  scene.global_ambient = color_or(root, "ambient", scene.global_ambient);
  scene.viewer = choice_or(root, "viewer", {"local", "infinite"}, scene.viewer);
  scene.two_sided = boolean_or(root, "two_sided", scene.two_sided);
  scene.trace = boolean_or(root, "trace", scene.trace);
  if (const auto depth = root.find("max_trace_depth")) scene.max_trace_depth = depth->integer(1, 64);
  if (const auto env = root.find("environment")) scene.environment = read_environment(*env);

  if (const auto lights = root.find("lights")) {
    const std::size_t n = lights->array_size();
    for (std::size_t i = 0; i < n; ++i) scene.lights.push_back(read_light(lights->element(i)));
  }
  scene.materials = read_materials(root.required("materials"));

  const JsonField objects = root.required("objects");
  const std::size_t n = objects.array_size();
  if (n == 0) objects.fail("must hold at least one object");
  for (std::size_t i = 0; i < n; ++i)
    scene.objects.push_back(
        read_object(objects.element(i), i, scene.materials, base_dir, options, stats));
  return scene;
}

}  // namespace detail

Scene parse_scene(const std::string& json_text, const std::string& path_for_messages,
                  const std::string& base_dir, const LoadOptions& options, LoadStats* stats) {
  const nlohmann::json document = parse_json(json_text, path_for_messages);
  LoadStats local;
  Scene scene = detail::read_scene(detail::JsonField(document, "", path_for_messages),
                                   path_for_messages, base_dir, options, local);
  local.files.insert(local.files.begin(), path_for_messages);
  if (stats) *stats = local;
  return scene;
}

Scene load_scene(const std::string& path, const LoadOptions& options, LoadStats* stats) {
  const std::string text = read_input_file(path, kMaxJsonInputBytes, "scene file");
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(text, path, base_dir.empty() ? "." : base_dir, options, stats);
}

}  // namespace shadeproof::model
