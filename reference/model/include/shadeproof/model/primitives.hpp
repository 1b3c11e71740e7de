// Generated meshes with analytic normals (docs/scene-format.md#shapes).
//
// Every generator returns an indexed mesh in object space, triangles counter-clockwise seen
// from outside (the face normal (p1 − p0) × (p2 − p0) points outward), no zero-area
// triangle, and `analytic_normals` parallel to `positions` holding the exact unit normal of
// the ideal surface at each vertex (computed from the angles, not by normalising the
// position, so it is correctly rounded up to the sin/cos error of a few ulps of double).
// Preconditions are the scene format's ranges; the loader checks them.
#pragma once

#include "shadeproof/model/scene.hpp"

namespace shadeproof::model {

// Sphere |p| = radius, poles (0, ±radius, 0). Rings at polar angles θ_i = π·i/stacks
// (i = 1..stacks−1), `slices` vertices each at azimuth φ_j = 2π·j/slices; the two poles are
// single vertices joined to the first and last ring by triangle fans.
// Vertices 2 + slices·(stacks − 1); triangles 2·slices·(stacks − 1). n = p/|p|.
// stacks >= 2, slices >= 3, radius > 0.
Mesh uv_sphere(double radius, int stacks, int slices);

// The rectangle |x| <= size_x/2, |z| <= size_z/2 of the plane y = 0, divided into
// nx × nz cells of two triangles; counter-clockwise seen from +y, n = (0, 1, 0).
// Vertices (nx + 1)(nz + 1); triangles 2·nx·nz. sizes > 0, divisions >= 1.
Mesh plane(double size_x, double size_z, int divisions_x, int divisions_z);

// The axis-aligned cube |x|, |y|, |z| <= size/2: 6 faces of 4 vertices each (split so that
// each face carries its own normal), 24 vertices, 12 triangles. size > 0.
Mesh cube(double size);

// The torus around the y axis: tube centre c(φ) = R·(cos φ, 0, sin φ), surface point
// p = c(φ) + r·n with n = (cos θ cos φ, sin θ, cos θ sin φ), φ_i = 2π·i/major_segments,
// θ_j = 2π·j/minor_segments. Vertices M·m, triangles 2·M·m.
// 0 < minor_radius < major_radius, segments >= 3.
Mesh torus(double major_radius, double minor_radius, int major_segments, int minor_segments);

}  // namespace shadeproof::model
