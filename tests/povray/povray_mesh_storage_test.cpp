// Why mesh highlights exceed the 16-bit bound against POV-Ray (docs/povray.md). The suspect
// was POV-Ray's float storage of mesh2 vertices and normals, amplified by the highlight's
// exponent n: an error δ in N·H becomes about n·(N·H)^(n−1)·δ·Ks·Is in Blinn's term. Measured
// here on obj_mesh (Blinn, n = 48), that is not the cause: the predicted amplification of the
// normals' rounding is far below the excess, and the reference rendering the very mesh POV-Ray
// holds (world-space positions and corner normals rounded to float) still leaves it. A single
// small triangle shows where it comes from: POV-Ray's own arithmetic on a triangle small
// compared with its distance from the origin.
#include "povray_test_util.hpp"
#include "shadeproof/model/scene_io.hpp"
#include "shadeproof/model/world_mesh.hpp"

#if SHADEPROOF_HAVE_REFERENCE
#include "shadeproof/render/reference_renderer.hpp"
#endif

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace shadeproof::povray::test {
namespace {

#if SHADEPROOF_HAVE_REFERENCE

model::Vec3 to_float(const model::Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// Every mesh as the exporter writes it (world space, one normal per corner, face normals left
// to the renderer) and POV-Ray stores it (float), as a scene the reference can render: the
// corners split so that each keeps its own normal, the same triangles in the same order (so
// the same primitive ids).
model::Scene as_povray_stores_meshes(const model::Scene& scene) {
  model::Scene out = scene;
  for (model::Object& object : out.objects) {
    if (object.kind != model::ObjectKind::mesh) continue;
    const bool with_normals =
        object.shading == model::Shading::phong && object.normals != model::NormalSource::face;
    model::Object copy = object;
    if (!with_normals) copy.normals = model::NormalSource::face;
    const model::WorldMesh world = model::world_mesh(copy);
    model::Mesh mesh;
    for (std::size_t t = 0; t < world.triangles.size(); ++t) {
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      for (int k = 0; k < 3; ++k) {
        mesh.positions.push_back(to_float(world.positions[world.triangles[t][k]]));
        if (with_normals) mesh.file_normals.push_back(to_float(world.corner_normals[t][k]));
      }
      mesh.triangles.push_back({base, base + 1, base + 2});
    }
    object.mesh = std::move(mesh);
    object.transform = model::Mat4::Identity();
    object.normals = with_normals ? model::NormalSource::file : model::NormalSource::face;
  }
  return out;
}

struct Excess {
  int values = 0;        // values below 1 beyond half a step + 1e-6
  double worst = 0;      // largest |POV − reference| among values below 1
};

// Values below 1 come from the 16-bit PNG: within half a step of POV-Ray's value, plus 1e-6 for
// its float colour arithmetic.
Excess excess(const model::Image& pov, const model::Image& ref) {
  Excess e;
  for (std::size_t k = 0; k < pov.pixel_count(); ++k) {
    const float* a[3] = {&pov.r[k], &pov.g[k], &pov.b[k]};
    const float* b[3] = {&ref.r[k], &ref.g[k], &ref.b[k]};
    for (int c = 0; c < 3; ++c) {
      if (*a[c] >= 1) continue;
      const double d = std::abs(static_cast<double>(*a[c]) - static_cast<double>(*b[c]));
      e.worst = std::max(e.worst, d);
      e.values += d > kTolerance;
    }
  }
  return e;
}

model::Image reference_raycast(const model::Scene& scene) {
  reference::RenderOptions options;
  options.precision_bits = 53;
  options.visibility = reference::VisibilityRequest::raycast;
  options.threads = 2;
  return reference::render(scene, options);
}

TEST(PovrayMeshStorage, FloatVerticesAndNormalsDoNotExplainTheExcess) {
  SHADEPROOF_REQUIRE_POVRAY();
  // obj_mesh at its suite size: the torus knot twice (file and averaged vertex normals), Blinn
  // n = 48, Ks = 0.5, lights with Is = 0.9 and 0.3.
  const model::Scene scene =
      model::load_scene(std::string(SHADEPROOF_SCENES_DIR) + "/obj_mesh.json");
  for (const auto& t : classify(scene)) ASSERT_NE(t.fidelity, Fidelity::not_expressible) << t.term;
  const model::Image pov = render(scene, Options{});
  const model::Image exact = reference_raycast(scene);
  const model::Image stored = reference_raycast(as_povray_stores_meshes(scene));
  const Excess against_exact = excess(pov, exact);
  const Excess against_stored = excess(pov, stored);
  // The storage effect alone, as the reference measures it (values below 1).
  double storage = 0;
  for (std::size_t k = 0; k < exact.pixel_count(); ++k)
    if (exact.g[k] < 1)
      storage = std::max(storage, std::abs(static_cast<double>(exact.g[k]) -
                                           static_cast<double>(stored.g[k])));
  // A unit normal rounded to float moves by at most √3·2⁻²⁵ (half an ulp per component below
  // 1); so does N·H, and the highlight by n·Ks·ΣIs times that.
  const double predicted = 48 * 0.5 * (0.9 + 0.3) * std::sqrt(3.0) * 0x1p-25;
  std::printf("obj_mesh: against the exact mesh %d values beyond %.3g (worst %.3g); against the "
              "float mesh %d (worst %.3g); float storage moves values by up to %.3g; normal "
              "rounding predicts at most %.3g\n",
              against_exact.values, kTolerance, against_exact.worst, against_stored.values,
              against_stored.worst, storage, predicted);
  EXPECT_GT(against_exact.values, 0);                         // the excess is there
  EXPECT_GT(against_exact.worst - kTolerance, 2 * predicted);  // normals alone: too small
  EXPECT_GT(storage, 0.0);                                    // storage does move values
  EXPECT_GT(against_stored.values, 0);  // but the float mesh leaves the excess in place
}

#endif

// One small smooth triangle (edge ~0.02, normals 0.3–0.6 apart, tilted 60° to the view) with a
// Blinn highlight n = 500, against the closed form on the float-rounded vertices and unit
// normals POV-Ray stores. Centred at the origin it matches to half a 16-bit step; moved to
// z = 3 (the same triangle, the same view) it does not: POV-Ray's own arithmetic on the triangle
// loses accuracy in proportion to its distance from the origin over its size — what a plane
// distance or plane normal kept as float would do (an offset of ~|P|·2⁻²⁴ moves the hit point
// across a small triangle, and with it the interpolation weights). A large triangle at z = 3
// is exact again.
struct SmoothTriangleResult {
  int pixels = 0, beyond = 0;  // pixels inside the triangle, beyond the 16-bit bound
  double worst = 0;
};

SmoothTriangleResult smooth_triangle_highlight(double z, double size) {
  using V3 = Eigen::Vector3d;
  auto to_f = [](const V3& v) -> V3 {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
  };
  auto vec = [](const V3& v) {
    char b[120];
    std::snprintf(b, sizeof b, "<%.17g,%.17g,%.17g>", v.x(), v.y(), v.z());
    return std::string(b);
  };
  const double tilt = 60 * std::numbers::pi / 180, n = 500;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, V3::UnitX()).toRotationMatrix();
  const V3 corner[3] = {R * V3(-size, -size, 0) + V3(0, 0, z), R * V3(size, -size, 0) + V3(0, 0, z),
                        R * V3(0, size, 0) + V3(0, 0, z)};
  const V3 normal[3] = {R * V3(0.3, 0.1, 1).normalized(), R * V3(-0.3, 0.05, 1).normalized(),
                        R * V3(0.05, -0.3, 1).normalized()};
  const V3 eye(0, 0, 5), light(0, -3.4641, z - 2);  // the mirror direction of the view
  const int w = 32;
  const double fov = 2 * std::atan(1.1 * size / (5 - z)) * 180 / std::numbers::pi;
  char finish[200];
  std::snprintf(finish, sizeof finish,
                "finish { ambient 0 emission 0 diffuse 0 brilliance 1 phong 0 specular 0.9 "
                "roughness %.17g }",
                1 / n);
  const std::string sdl =
      header_sdl() + camera_sdl(fov, w, w) + "light_source { " + vec(light) +
      " color rgb <1,1,1> }\nmesh2 { vertex_vectors { 3, " + vec(corner[0]) + ", " +
      vec(corner[1]) + ", " + vec(corner[2]) + " }\n normal_vectors { 3, " + vec(normal[0]) +
      ", " + vec(normal[1]) + ", " + vec(normal[2]) +
      " }\n face_indices { 1, <0,1,2> } normal_indices { 1, <0,1,2> }\n no_shadow texture { "
      "pigment { rgb 1 } " + finish + " } }\n";
  const model::Image image = run_sdl(sdl, w, w, OutputFormat::png16, Options{});
  // The closed form on what POV-Ray stores: float vertices, float unit normals.
  V3 p[3], m[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = to_f(corner[k]);
    m[k] = to_f(normal[k]);
  }
  const V3 face = (p[1] - p[0]).cross(p[2] - p[0]);
  const double t = std::tan(fov * std::numbers::pi / 360);
  SmoothTriangleResult out;
  for (int j = 0; j < w; ++j)
    for (int i = 0; i < w; ++i) {
      const V3 d = V3((2 * (i + 0.5) / w - 1) * t, (1 - 2 * (j + 0.5) / w) * t, -1).normalized();
      const V3 P = eye + (p[0] - eye).dot(face) / d.dot(face) * d;
      const double b0 = (p[2] - p[1]).cross(P - p[1]).dot(face) / face.squaredNorm();
      const double b1 = (p[0] - p[2]).cross(P - p[2]).dot(face) / face.squaredNorm();
      const double b2 = 1 - b0 - b1;
      if (std::min({b0, b1, b2}) < 1e-3) continue;  // inside, away from the edges
      const V3 N = (b0 * m[0] + b1 * m[1] + b2 * m[2]).normalized();
      const V3 L = (light - P).normalized();
      const V3 Hv = (L - d).normalized();
      const double want = N.dot(L) > 0 ? 0.9 * std::pow(std::max(N.dot(Hv), 0.0), n) : 0.0;
      const double e = std::abs(static_cast<double>(image.r[image.index(i, j)]) - want);
      ++out.pixels;
      out.worst = std::max(out.worst, e);
      out.beyond += e > kTolerance;
    }
  return out;
}

TEST(PovrayMeshStorage, SmallTrianglesFarFromTheOriginLoseInterpolationAccuracy) {
  SHADEPROOF_REQUIRE_POVRAY();
  const SmoothTriangleResult at_origin = smooth_triangle_highlight(0, 0.01);
  const SmoothTriangleResult far = smooth_triangle_highlight(3, 0.01);
  const SmoothTriangleResult large = smooth_triangle_highlight(3, 1);
  std::printf("small triangle at the origin: %d of %d pixels beyond the bound (worst %.3g); at "
              "z = 3: %d (worst %.3g); a large one at z = 3: %d (worst %.3g)\n",
              at_origin.beyond, at_origin.pixels, at_origin.worst, far.beyond,
              far.worst, large.beyond, large.worst);
  EXPECT_GT(at_origin.pixels, 100);
  EXPECT_EQ(at_origin.beyond, 0);
  EXPECT_GT(far.beyond, 10);
  EXPECT_GT(far.worst, 2 * kTolerance);
  EXPECT_EQ(large.beyond, 0);
}

#if !SHADEPROOF_HAVE_REFERENCE

TEST(PovrayMeshStorage, FloatVerticesAndNormalsDoNotExplainTheExcess) {
  GTEST_SKIP() << "reference renderer unavailable in this build";
}

#endif

}  // namespace
}  // namespace shadeproof::povray::test
