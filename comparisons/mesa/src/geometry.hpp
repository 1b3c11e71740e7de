// The scene as OpenGL receives it: everything in eye space, formed in double and rounded to
// float32 once (docs/mesa.md, "Geometry").
#pragma once

#include "shadeproof/mesa/mesa_backend.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace shadeproof::mesa::detail {

// One vertex of the vertex buffer.
//   raster    the eye-space position moved in its view plane (same depth) so that it projects
//             onto the reference's snapped grid point (1/256 pixel, docs/conventions.md step
//             4): the driver then snaps it to the same point and interpolates from the same
//             window positions; vertices nearer than the near plane are left as they are (the
//             driver clips them). gl_Vertex: fixed-function lighting is evaluated here.
//   position  the exact eye-space position (gl_MultiTexCoord1): the GLSL programs light here.
//   normal    the eye-space normal (gl_Normal).
//   id_parts  the primitive id + 1 as two float32 integers (gl_MultiTexCoord0: lo = (id+1) mod
//             4096, hi = (id+1) / 4096, limits.hpp).
struct Vertex {
  float raster[3];
  float position[3];
  float normal[3];
  float id_parts[2];
};

struct Draw {
  std::size_t object = 0;  // index into Scene::objects
  Program program = Program::fixed_function;
  std::size_t first = 0;   // first vertex in Geometry::vertices
  std::size_t count = 0;   // vertices (3 per triangle)
};

struct EyeLight {
  float position[4];   // (S, 1) or (L, 0), eye space
  float ambient[3], diffuse[3], specular[3];
  float attenuation[4];  // k0, k1, k2, clamp
};

struct Geometry {
  std::vector<Vertex> vertices;  // every triangle's three corners, unshared
  std::vector<Draw> draws;       // one per mesh object, in scene order
  std::vector<EyeLight> lights;
  Eigen::Matrix3d world_to_eye;  // rows: right, up', −forward
  Eigen::Vector3d eye;           // world position of the eye
  // The column-major projection matrix: x_c = x/(t·a), y_c = −y/t (image row 0 at the top
  // is window row 0, so the float buffer reads back top row first), w_c = −z, and z_c
  // mapping [near, far] to [−1, 1].
  std::array<double, 16> projection;
  double tan_half_fov = 1, aspect = 1;  // t = tan(fov_y/2), a = W/H
};

Geometry build_geometry(const model::Scene& scene, const std::vector<Program>& programs);

}  // namespace shadeproof::mesa::detail
