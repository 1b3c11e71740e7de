// Why mesh highlights exceed the 16-bit bound against POV-Ray (docs/povray.md). The suspect
// was POV-Ray's float storage of mesh2 vertices and normals, amplified by the highlight's
// exponent n: an error δ in N·H becomes about n·(N·H)^(n−1)·δ·Ks·Is in Blinn's term. Measured
// here on obj_mesh (Blinn, n = 48), that is not the cause: the predicted amplification of the
// normals' rounding is far below the excess, and the reference rendering the very mesh POV-Ray
// holds (world-space positions and corner normals rounded to float) still leaves it.
#include "povray_test_util.hpp"
#include "shadeproof/model/scene_io.hpp"
#include "world_mesh.hpp"

#if SHADEPROOF_HAVE_REFERENCE
#include "shadeproof/render/reference_renderer.hpp"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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
    const detail::WorldMesh world = detail::world_mesh(copy);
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

#else

TEST(PovrayMeshStorage, FloatVerticesAndNormalsDoNotExplainTheExcess) {
  GTEST_SKIP() << "reference renderer unavailable in this build";
}

#endif

}  // namespace
}  // namespace shadeproof::povray::test
