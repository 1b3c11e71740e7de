// Loading and validating scene.json (docs/scene-format.md, schema/scene.schema.json).
#pragma once

#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shadeproof::model {

// The most triangles a scene may hold, all its meshes together (generated and OBJ): counted
// before any is generated or read, so that 65536 × 65536 segments are refused, not allocated.
// About 1.3 GB of mesh data in double; docs/robustness.md.
constexpr std::uint64_t kMaxSceneTriangles = std::uint64_t{1} << 24;

struct LoadOptions {
  // Refuse scenes with more pixels than this (width·height); at most kMaxPixelsLimit.
  std::uint64_t max_pixels = kDefaultMaxPixels;
  // Refuse scenes with more triangles than this; a larger value is kMaxSceneTriangles.
  std::uint64_t max_triangles = kMaxSceneTriangles;
  // When not empty: OBJ paths must lead to a file inside this folder (symbolic links
  // resolved), or the scene is refused at /objects/N/shape/path. Empty: followed anywhere.
  std::string confine_dir;
};

struct LoadStats {
  std::uint64_t zero_area_triangles = 0;  // skipped at load (degenerate in object space)
  std::vector<std::string> files;         // every file read: the scene, then its OBJ files
  std::uint64_t triangles = 0;            // every mesh's, as loaded so far
};

// Loads, tessellates and validates everything (OBJ files included) before returning; throws
// InputError naming the file, the JSON pointer or OBJ line, and the problem. Nothing is
// rendered or written for a refused scene.
Scene load_scene(const std::string& path, const LoadOptions& options = {},
                 LoadStats* stats = nullptr);
Scene parse_scene(const std::string& json_text, const std::string& path_for_messages,
                  const std::string& base_dir, const LoadOptions& options = {},
                  LoadStats* stats = nullptr);

}  // namespace shadeproof::model
