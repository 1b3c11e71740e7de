// Wavefront OBJ → Mesh with tinyobjloader (obj_load.hpp).
//
// tinyobjloader reports neither line numbers nor out-of-range indices (it skips or clamps
// them), so the text is first scanned here: every v/vn line must hold three finite numbers
// and every f index must address an existing element (positive indices anywhere in the
// file, negative ones relative to the elements read so far, 0 never). The parse itself is
// tinyobjloader's; the triangulation is done here, in linear time (tinyobjloader's ear
// clipping takes minutes on one face of 200 000 vertices).
#include "obj_load.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <Eigen/Geometry>
#include <tiny_obj_loader.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace shadeproof::model::detail {

namespace {

struct ObjScan {
  std::size_t positions = 0, normals = 0, texcoords = 0;
  // The v and vn values, in file order (the order tinyobjloader indexes them), read with
  // strtod: correctly rounded, where tinyobjloader's own reader is not (it reads "0.6" one
  // ulp off).
  std::vector<Vec3> position_values, normal_values;
  // Corners of every face, in file order: tinyobjloader counts them in an unsigned char
  // (a face of 256 vertices would be 0 there).
  std::vector<std::uint32_t> face_sizes;
  // Every face's corners as the scan reads them (0-based position and normal indices, the
  // normal -1 when absent), and the line of each face: tinyobjloader's reading is checked
  // against them corner by corner.
  std::vector<std::array<int, 2>> corners;
  std::vector<std::size_t> face_lines;
  std::uint64_t triangles = 0;  // after triangulation, zero-area ones included
  std::size_t first_line_without_normals = 0;
};

// Bounds on what one file may make the loader hold (docs/robustness.md): triangles up to the
// scene's remaining budget, and as many v and vn lines as three times the scene's budget of
// triangles (each triangle may have its own three corners).
constexpr std::size_t kMaxElements = 3 * kMaxSceneTriangles;

// Every line ending ("\r\n", "\n" and a lone "\r") as "\n": tinyobjloader ends lines at
// '\r' too, and the scan below must see the same lines it does.
std::string with_newlines(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else {
      out += '\n';
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    }
  }
  return out;
}

[[noreturn]] void fail_line(const std::string& path, std::size_t line, const std::string& problem) {
  throw InputError(path, "line " + std::to_string(line), problem);
}

std::vector<std::string> split_whitespace(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  for (std::string token; in >> token;) tokens.push_back(token);
  return tokens;
}

bool parse_finite(const std::string& token, double& value) {  // strtod: correctly rounded
  char* end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0' && std::isfinite(value);
}

// A byte below 0x20 other than tab, or 0x7f: tinyobjloader ends a line at NUL and takes only
// space and tab as whitespace, so a NUL, vertical tab or form feed would make it read a line
// other than the scan does. Returns the first such byte's position on the line, or npos.
std::size_t control_byte(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f) return i;
  }
  return std::string::npos;
}

std::string hex_byte(unsigned char c) {
  static const char* digits = "0123456789abcdef";
  return std::string("0x") + digits[c >> 4] + digits[c & 15];
}

// Checks one index of kind `what` against `so_far` elements read before this line and
// `total` in the whole file; returns it 0-based and absolute.
int check_index(const std::string& path, std::size_t line, const std::string& token,
                const char* what, std::size_t so_far, std::size_t total) {
  char* end = nullptr;
  const long index = std::strtol(token.c_str(), &end, 10);
  if (end == token.c_str() || *end != '\0')
    fail_line(path, line, std::string("malformed ") + what + " index '" + token + "'");
  // |index| in unsigned arithmetic: strtol saturates at LONG_MIN, whose negation overflows.
  const unsigned long magnitude = index < 0 ? 0ul - static_cast<unsigned long>(index)
                                            : static_cast<unsigned long>(index);
  const bool ok = index > 0 ? magnitude <= total : index < 0 && magnitude <= so_far;
  if (!ok) {
    const std::string range = index < 0 ? std::to_string(so_far) + " defined before this line"
                                        : std::to_string(total) + " in the file";
    fail_line(path, line, std::string(what) + " index " + token + " is out of range (" + range +
                              ")");
  }
  // In range means |index| ≤ the element count, itself bounded by kMaxElements < 2^31.
  return index > 0 ? static_cast<int>(index - 1) : static_cast<int>(so_far - magnitude);
}

// A normal is normalised by every backend, some in float32: zero has no direction, and one
// whose largest component is below 1e-18 or above 1e18 under- or overflows float32 when
// squared.
void check_normal(const std::string& path, std::size_t line, const Vec3& normal) {
  const double largest = normal.cwiseAbs().maxCoeff();
  if (largest == 0) fail_line(path, line, "a normal must not be zero (it has no direction)");
  if (largest < 1e-18 || largest > 1e18)
    fail_line(path, line, "a normal's largest component must be in [1e-18, 1e18] in magnitude");
}

// Pass 1: counts, so that pass 2 can check forward (positive) references.
ObjScan count_elements(const std::string& text) {
  ObjScan scan;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto tokens = split_whitespace(line);
    if (tokens.empty()) continue;
    if (tokens[0] == "v") ++scan.positions;
    if (tokens[0] == "vn") ++scan.normals;
    if (tokens[0] == "vt") ++scan.texcoords;
  }
  return scan;
}

ObjScan scan_obj(const std::string& text, const std::string& path,
               std::uint64_t max_triangles) {
  const ObjScan total = count_elements(text);
  ObjScan seen;
  std::istringstream in(text);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (const std::size_t at = control_byte(line); at != std::string::npos)
      fail_line(path, number, "the control character " +
                                  hex_byte(static_cast<unsigned char>(line[at])) + " at column " +
                                  std::to_string(at + 1) +
                                  " (an OBJ line holds text, spaces and tabs only)");
    const auto tokens = split_whitespace(line);
    if (tokens.empty() || tokens[0].starts_with("#")) continue;
    const std::string& kind = tokens[0];
    if (kind == "v" || kind == "vn") {
      Vec3 value;
      if (tokens.size() < 4 || !parse_finite(tokens[1], value.x()) ||
          !parse_finite(tokens[2], value.y()) || !parse_finite(tokens[3], value.z()))
        fail_line(path, number, "expected '" + kind + " x y z' with three finite numbers");
      if (kind == "vn") check_normal(path, number, value);
      std::size_t& count = kind == "v" ? seen.positions : seen.normals;
      if (++count > kMaxElements)
        fail_line(path, number, "more than " + std::to_string(kMaxElements) + " '" + kind +
                                    "' lines (the most a scene may use)");
      (kind == "v" ? seen.position_values : seen.normal_values).push_back(value);
    } else if (kind == "vt") {
      ++seen.texcoords;
    } else if (kind == "f") {
      if (tokens.size() < 4) fail_line(path, number, "a face needs at least 3 vertices");
      seen.triangles += tokens.size() - 3;
      if (seen.triangles > max_triangles)
        fail_line(path, number, "more than " + std::to_string(max_triangles) +
                                    " triangles (the scene's budget left for this file)");
      bool all_normals = true;
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        // v, v/vt, v//vn or v/vt/vn
        const std::string& t = tokens[i];
        const auto slash1 = t.find('/');
        const auto slash2 = slash1 == std::string::npos ? slash1 : t.find('/', slash1 + 1);
        std::array<int, 2> corner = {
            check_index(path, number, t.substr(0, slash1), "vertex", seen.positions,
                        total.positions),
            -1};
        if (slash1 != std::string::npos) {
          const std::string vt = t.substr(slash1 + 1, slash2 == std::string::npos
                                                          ? std::string::npos
                                                          : slash2 - slash1 - 1);
          if (!vt.empty())
            check_index(path, number, vt, "texture coordinate", seen.texcoords, total.texcoords);
        }
        if (slash2 != std::string::npos)
          corner[1] =
              check_index(path, number, t.substr(slash2 + 1), "normal", seen.normals, total.normals);
        else
          all_normals = false;
        seen.corners.push_back(corner);
      }
      seen.face_sizes.push_back(static_cast<std::uint32_t>(tokens.size() - 1));
      seen.face_lines.push_back(number);
      if (!all_normals && seen.first_line_without_normals == 0)
        seen.first_line_without_normals = number;
    }
  }
  return seen;
}

}  // namespace

std::string obj_file_problem(const std::string& path) {
  if (std::string problem = input_file_problem(path); !problem.empty()) return problem;
  if (access(path.c_str(), R_OK) != 0) return std::strerror(errno);
  return "";
}

// The triangles of one face of `count` corners: a triangle as it is; a quad split along its
// shorter diagonal (as tinyobjloader splits it); a larger polygon fanned from its first
// corner (it is taken to be convex).
template <class Position>
std::vector<std::array<std::size_t, 3>> triangulate(std::size_t count, const Position& at) {
  if (count == 4) {
    const bool diagonal_02 = (at(2) - at(0)).squaredNorm() < (at(3) - at(1)).squaredNorm();
    if (diagonal_02) return {{0, 1, 2}, {0, 2, 3}};
    return {{0, 1, 3}, {1, 2, 3}};
  }
  std::vector<std::array<std::size_t, 3>> triangles;
  for (std::size_t k = 1; k + 1 < count; ++k) triangles.push_back({0, k, k + 1});
  return triangles;
}

ObjMesh load_obj(const std::string& path, std::uint64_t max_triangles) {
  return parse_obj(read_input_file(path, kMaxObjBytes, "OBJ file"), path, max_triangles);
}

ObjMesh parse_obj(const std::string& raw_text, const std::string& path,
                  std::uint64_t max_triangles) {
  const std::string text = with_newlines(raw_text);
  const ObjScan scan = scan_obj(text, path, max_triangles);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream stream(text);
  tinyobj::MaterialReader* no_materials = nullptr;  // materials are the scene's, not the MTL's
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, no_materials,
                        /*triangulate=*/false))
    throw InputError(path, "", "not a readable OBJ file: " + err);

  ObjMesh result;
  result.first_line_without_normals = scan.first_line_without_normals;
  const bool with_normals = !scan.face_sizes.empty() && scan.first_line_without_normals == 0;
  auto position = [&](const tinyobj::index_t& i) {
    return scan.position_values[static_cast<std::size_t>(i.vertex_index)];
  };
  // One output vertex per distinct (position, normal) index pair.
  std::map<std::pair<int, int>, std::uint32_t> vertex_of;
  auto vertex = [&](const tinyobj::index_t& index) {
    const std::pair<int, int> key{index.vertex_index, with_normals ? index.normal_index : -1};
    const auto [it, inserted] =
        vertex_of.emplace(key, static_cast<std::uint32_t>(result.mesh.positions.size()));
    if (inserted) {
      result.mesh.positions.push_back(position(index));
      if (with_normals)
        result.mesh.file_normals.push_back(
            scan.normal_values[static_cast<std::size_t>(index.normal_index)]);
    }
    return it->second;
  };

  // The faces in file order, their sizes from the scan; tinyobjloader's indices of every
  // shape, one after the other, are the same corners in the same order.
  std::vector<tinyobj::index_t> corners_in_order;
  for (const tinyobj::shape_t& shape : shapes)
    corners_in_order.insert(corners_in_order.end(), shape.mesh.indices.begin(),
                            shape.mesh.indices.end());
  // tinyobjloader must read every corner as the scan did (the indices used below were
  // checked there): a face it reads otherwise is refused at its line, never indexed.
  if (corners_in_order.size() != scan.corners.size())
    throw InputError(path, "",
                     "tinyobjloader read " + std::to_string(corners_in_order.size()) +
                         " face corners where the file holds " +
                         std::to_string(scan.corners.size()));
  std::size_t offset = 0;
  for (std::size_t f = 0; f < scan.face_sizes.size(); ++f) {
    const std::uint32_t count = scan.face_sizes[f];
    const tinyobj::index_t* face = &corners_in_order[offset];
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::array<int, 2>& expected = scan.corners[offset + k];
      if (face[k].vertex_index != expected[0] || face[k].normal_index != expected[1])
        fail_line(path, scan.face_lines[f],
                  "tinyobjloader reads corner " + std::to_string(k + 1) +
                      " of this face differently (its vertex or normal index)");
    }
    offset += count;
    const auto corner_position = [&](std::size_t k) { return position(face[k]); };
    for (const auto& [i, j, k] : triangulate(static_cast<std::size_t>(count), corner_position)) {
      const std::array<tinyobj::index_t, 3> corners = {face[i], face[j], face[k]};
      const Vec3 p0 = position(corners[0]);
      // Zero area in object space: (p1 − p0) × (p2 − p0) exactly 0 in double.
      if ((position(corners[1]) - p0).cross(position(corners[2]) - p0) == Vec3::Zero()) {
        ++result.zero_area_triangles;
        continue;
      }
      result.mesh.triangles.push_back({vertex(corners[0]), vertex(corners[1]), vertex(corners[2])});
    }
  }
  if (result.mesh.triangles.empty())
    throw InputError(path, "",
                     result.zero_area_triangles > 0
                         ? "no triangles: all " + std::to_string(result.zero_area_triangles) +
                               " have zero area"
                         : "no triangles (no 'f' lines)");
  return result;
}

}  // namespace shadeproof::model::detail
