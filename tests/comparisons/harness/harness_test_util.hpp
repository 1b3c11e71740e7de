// Shared by the harness tests: temporary folders, a tiny suite written on the spot, and the
// example cmd renderer.
#pragma once

#include "shadeproof/harness/io_util.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace shadeproof::harness::testing {

// The repository root, from this file's own path (tests/comparisons/harness/…).
inline std::filesystem::path source_root() {
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path().parent_path();
}

inline std::string python3() { return "/usr/bin/python3"; }

inline std::string constant_renderer() {
  return (source_root() / "comparisons" / "examples" / "constant_renderer.py").string();
}

// A fresh, empty directory under the system's temporary folder.
inline std::filesystem::path make_temp_dir(const std::string& tag) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / ("shadeproof-" + tag + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) std::abort();
  return pattern;
}

// A 32×32 scene: a rotated cube, one point light; `trace` asks for ray tracing (the example
// cmd renderer refuses it with exit code 4).
inline std::string tiny_scene(const std::string& name, const std::string& shading, bool trace) {
  return R"({
  "name": ")" + name + R"(",
  "camera": {"eye": [0.0, 1.2, 4.2], "target": [0.0, 0.0, 0.0], "up": [0.0, 1.0, 0.0],
             "fov_y": 40.0, "width": 32, "height": 32, "near": 0.1, "far": 100.0},
  "background": [0.0, 0.0, 0.0],
  "ambient": [0.2, 0.2, 0.2],
  "trace": )" + (trace ? "true" : "false") + R"(,
  "lights": [{"type": "point", "position": [3.0, 4.0, 5.0], "ambient": [0.05, 0.05, 0.05],
              "diffuse": [1.0, 1.0, 1.0], "specular": [1.0, 1.0, 1.0], "attenuation": "none"}],
  "materials": {"red": {"ambient": [0.3, 0.1, 0.1], "diffuse": [0.8, 0.25, 0.2],
                        "specular": [0.3, 0.3, 0.3], "emission": [0.0, 0.0, 0.0],
                        "shininess": 16.0, "specular_model": "blinn"}},
  "objects": [{"name": "cube", "shape": {"type": "cube", "size": 1.6}, "material": "red",
               "transform": {"rotate": [{"axis": [0.0, 1.0, 0.0], "degrees": 30.0}]},
               "shading": ")" + shading + R"(", "normals": "face",
               "interpolation": "perspective", "cull": "back"}]
}
)";
}

// Three scenes (alpha_flat, beta_phong, gamma_trace) and the given gate file.
inline std::filesystem::path write_tiny_suite(const std::filesystem::path& dir,
                                              const std::string& gate_json) {
  std::filesystem::create_directories(dir);
  write_text_file((dir / "alpha_flat.json").string(), tiny_scene("alpha_flat", "flat", false));
  write_text_file((dir / "beta_phong.json").string(), tiny_scene("beta_phong", "phong", false));
  write_text_file((dir / "gamma_trace.json").string(), tiny_scene("gamma_trace", "phong", true));
  write_text_file((dir / "gate.json").string(), gate_json);
  return dir;
}

// --backend values of two constant renderers: cmd-half writes 0.5 everywhere, cmd-near
// 0.50000006 (the float above 0.5), cmd-far 0.6.
inline std::string constant_backend(const std::string& name, const std::string& value) {
  return name + "=cmd:" + python3() + " " + constant_renderer() + " {scene} {out} " + value +
         " " + value + " " + value;
}

}  // namespace shadeproof::harness::testing
