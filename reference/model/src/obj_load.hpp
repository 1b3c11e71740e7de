// Wavefront OBJ → Mesh (private to the loader; docs/scene-format.md#obj).
#pragma once

#include "shadeproof/model/scene_io.hpp"

#include <cstdint>
#include <string>

namespace shadeproof::model::detail {

struct ObjMesh {
  Mesh mesh;  // file_normals filled when every face vertex has a normal
  // 0 when every face vertex has a normal, else the first line of a face with one missing.
  std::size_t first_line_without_normals = 0;
  std::uint64_t zero_area_triangles = 0;
};

// Reads `path` (lines ended by "\n", "\r\n" or "\r"; quads split along the shorter
// diagonal, larger polygons fanned from their first vertex; vertices split where
// position/normal index pairs differ, zero-area triangles skipped and counted). Throws
// InputError(path, "line N", problem) for a malformed line, an index out of range, a zero
// normal, or the line where the file passes `max_triangles` triangles (or kMaxElements v or
// vn lines), and InputError(path, "", problem) for a file with no triangle left. The caller
// reports files that cannot be opened (it knows the scene's JSON pointer): see
// obj_file_problem.
ObjMesh load_obj(const std::string& path, std::uint64_t max_triangles = kMaxSceneTriangles);
// The same for OBJ text already read; `path` names it in messages.
ObjMesh parse_obj(const std::string& text, const std::string& path,
                  std::uint64_t max_triangles = kMaxSceneTriangles);

// "" when `path` is a readable regular file, else why not ("No such file or directory",
// "Is a directory", "Permission denied").
std::string obj_file_problem(const std::string& path);

}  // namespace shadeproof::model::detail
