// Generated meshes with analytic normals (primitives.hpp).
#include "shadeproof/model/primitives.hpp"

#include <cmath>
#include <numbers>

namespace shadeproof::model {

namespace {

// (cos, sin) of the angle 2π·k/n. k/n is reduced to the first octant first, so the
// quarter, half and full turns come out exact (cos(π/2) is 0, not 6e-17) and values that
// should be equal by symmetry are bit-identical.
std::array<double, 2> cos_sin_of_turn(long k, long n) {
  k %= n;
  if (k < 0) k += n;
  // 8k/n octant index; mirror into [0, π/4] using exact symmetries of sin and cos.
  const long k8 = 8 * k;
  const long octant = k8 / n;
  auto angle = [&](long num) { return 2 * std::numbers::pi * static_cast<double>(num) /
                                      static_cast<double>(8 * n); };
  // The angle is 2π·k/n = (π/4)·octant + 2π·rem/(8n), rem = 8k − octant·n.
  const long rem = k8 - octant * n;
  double c = 0, s = 0;
  auto at = [&](long num) { return std::array<double, 2>{std::cos(angle(num)), std::sin(angle(num))}; };
  switch (octant) {
    case 0: { auto v = at(rem); c = v[0]; s = v[1]; break; }                  // θ
    case 1: { auto v = at(n - rem); c = v[1]; s = v[0]; break; }              // π/2 − θ'
    case 2: { auto v = at(rem); c = -v[1]; s = v[0]; break; }                 // π/2 + θ
    case 3: { auto v = at(n - rem); c = -v[0]; s = v[1]; break; }             // π − θ'
    case 4: { auto v = at(rem); c = -v[0]; s = -v[1]; break; }                // π + θ
    case 5: { auto v = at(n - rem); c = -v[1]; s = -v[0]; break; }            // 3π/2 − θ'
    case 6: { auto v = at(rem); c = v[1]; s = -v[0]; break; }                 // 3π/2 + θ
    default: { auto v = at(n - rem); c = v[0]; s = -v[1]; break; }           // 2π − θ'
  }
  return {c, s};
}

std::uint32_t u32(long i) { return static_cast<std::uint32_t>(i); }

}  // namespace

Mesh uv_sphere(double radius, int stacks, int slices) {
  Mesh mesh;
  auto add = [&](const Vec3& n) {
    mesh.analytic_normals.push_back(n);
    mesh.positions.push_back(radius * n);
  };
  add(Vec3(0, 1, 0));  // north pole, index 0
  for (int i = 1; i < stacks; ++i) {
    // Polar angle θ = π·i/stacks is half a turn of i/stacks: (cos, sin) of 2π·i/(2·stacks).
    const auto [cos_theta, sin_theta] = cos_sin_of_turn(i, 2L * stacks);
    for (int j = 0; j < slices; ++j) {
      const auto [cos_phi, sin_phi] = cos_sin_of_turn(j, slices);
      add(Vec3(sin_theta * cos_phi, cos_theta, sin_theta * sin_phi));
    }
  }
  add(Vec3(0, -1, 0));  // south pole
  const long south = 1L + static_cast<long>(stacks - 1) * slices;
  auto ring = [&](long i, long j) { return u32(1 + (i - 1) * slices + (j % slices)); };
  // Azimuth φ grows from +x toward +z, which seen from outside (from +y at the north pole)
  // is clockwise; so each triangle lists the larger φ first to wind counter-clockwise.
  for (long j = 0; j < slices; ++j) mesh.triangles.push_back({0u, ring(1, j + 1), ring(1, j)});
  for (long i = 1; i + 1 < stacks; ++i) {
    for (long j = 0; j < slices; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j)});
      mesh.triangles.push_back({ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  for (long j = 0; j < slices; ++j)
    mesh.triangles.push_back({u32(south), ring(stacks - 1, j), ring(stacks - 1, j + 1)});
  return mesh;
}

Mesh plane(double size_x, double size_z, int divisions_x, int divisions_z) {
  Mesh mesh;
  for (int k = 0; k <= divisions_z; ++k) {
    const double z = size_z * (static_cast<double>(k) / divisions_z - 0.5);
    for (int i = 0; i <= divisions_x; ++i) {
      const double x = size_x * (static_cast<double>(i) / divisions_x - 0.5);
      mesh.positions.emplace_back(x, 0.0, z);
      mesh.analytic_normals.emplace_back(0.0, 1.0, 0.0);
    }
  }
  auto at = [&](int i, int k) { return u32(static_cast<long>(k) * (divisions_x + 1) + i); };
  // (x0, z0) → (x0, z1) → (x1, z0): (0,0,1) × (1,0,0) = (0,1,0), counter-clockwise from +y.
  for (int k = 0; k < divisions_z; ++k) {
    for (int i = 0; i < divisions_x; ++i) {
      mesh.triangles.push_back({at(i, k), at(i, k + 1), at(i + 1, k)});
      mesh.triangles.push_back({at(i + 1, k), at(i, k + 1), at(i + 1, k + 1)});
    }
  }
  return mesh;
}

Mesh cube(double size) {
  Mesh mesh;
  const double h = size / 2;
  // Each face: outward normal n and tangents u, v with u × v = n; the corners
  // h·(n − u − v), h·(n + u − v), h·(n + u + v), h·(n − u + v) run counter-clockwise seen
  // from outside.
  struct Face { Vec3 n, u, v; };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  for (const Face& f : faces) {
    const auto base = u32(static_cast<long>(mesh.positions.size()));
    for (const auto& [su, sv] : {std::array{-1, -1}, std::array{1, -1}, std::array{1, 1},
                                 std::array{-1, 1}}) {
      mesh.positions.push_back(h * (f.n + su * f.u + sv * f.v));
      mesh.analytic_normals.push_back(f.n);
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  }
  return mesh;
}

Mesh torus(double major_radius, double minor_radius, int major_segments, int minor_segments) {
  Mesh mesh;
  for (int i = 0; i < major_segments; ++i) {
    const auto [cos_phi, sin_phi] = cos_sin_of_turn(i, major_segments);
    for (int j = 0; j < minor_segments; ++j) {
      const auto [cos_theta, sin_theta] = cos_sin_of_turn(j, minor_segments);
      const Vec3 n(cos_theta * cos_phi, sin_theta, cos_theta * sin_phi);
      const Vec3 c(major_radius * cos_phi, 0.0, major_radius * sin_phi);
      mesh.positions.push_back(c + minor_radius * n);
      mesh.analytic_normals.push_back(n);
    }
  }
  auto at = [&](long i, long j) {
    return u32((i % major_segments) * minor_segments + (j % minor_segments));
  };
  // ∂p/∂θ × ∂p/∂φ points along +n, so (i, j) → (i, j+1) → (i+1, j) winds outward.
  for (long i = 0; i < major_segments; ++i) {
    for (long j = 0; j < minor_segments; ++j) {
      mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
      mesh.triangles.push_back({at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
    }
  }
  return mesh;
}

}  // namespace shadeproof::model
