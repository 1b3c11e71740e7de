// Small scenes built in C++ for the fast path's tests, and the target parameter.
#pragma once

#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/model/scene.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace shadeproof::fast::testing {

// A camera at (0, 0, 1) looking down −Z with a 90° field of view: the plane z = 0 maps
// world x ∈ [−1, 1] to screen x ∈ [0, W] and world y ∈ [1, −1] to screen y ∈ [0, H].
inline model::Scene square_view_scene(int size) {
  model::Scene s;
  s.path = "test.json";
  s.name = "test";
  s.camera.eye = {0, 0, 1};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_deg = 90;
  s.camera.width = size;
  s.camera.height = size;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 100;
  s.viewer = model::Viewer::infinite;
  return s;
}

// World point on z = 0 of screen position (sx, sy) for square_view_scene(size).
inline model::Vec3 world_at_screen(double sx, double sy, int size) {
  return {2 * sx / size - 1, 1 - 2 * sy / size, 0};
}

inline model::Object mesh_object(std::vector<model::Vec3> positions,
                                 std::vector<std::array<std::uint32_t, 3>> triangles,
                                 model::Shading shading = model::Shading::phong) {
  model::Object o;
  o.name = "mesh";
  o.kind = model::ObjectKind::mesh;
  o.source = "test";
  o.mesh.positions = std::move(positions);
  o.mesh.triangles = std::move(triangles);
  o.shading = shading;
  o.normals = model::NormalSource::vertex;
  return o;
}

// Parameter: a target this CPU supports; the scalar fallback is always among them.
class TargetTest : public ::testing::TestWithParam<Target> {
 protected:
  Options options(Mode mode = Mode::accurate) const {
    Options o;
    o.target = GetParam();
    o.mode = mode;
    o.threads = 2;
    return o;
  }
};

inline std::string target_param_name(const ::testing::TestParamInfo<Target>& info) {
  return target_name(info.param);
}

}  // namespace shadeproof::fast::testing

#define SHADEPROOF_INSTANTIATE_FOR_TARGETS(Suite)                                        \
  INSTANTIATE_TEST_SUITE_P(Targets, Suite,                                                \
                           ::testing::ValuesIn(::shadeproof::fast::supported_targets()), \
                           ::shadeproof::fast::testing::target_param_name)
