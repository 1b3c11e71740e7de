// render_at<S> (job.hpp): one render pass in the scalar S. Included only by the per-scalar
// translation units render_at_*.cpp.
#pragma once

#include "job.hpp"
#include "raster.hpp"
#include "scene_s.hpp"
#include "trace.hpp"

#include "shadeproof/formulas/scalar.hpp"

namespace shadeproof::reference {

template <class S>
model::Image render_at(const model::Scene& scene, const Job& job, JobCounts& counts) {
  counts.precision_bits = formulas::significand_bits<S>();
  const SceneS<S> sc = make_scene<S>(scene);
  model::Image image(scene.camera.width, scene.camera.height);
  // Background pixels: scene.background (double → float, correctly rounded), coverage 0,
  // id 0, depth +inf.
  std::fill(image.r.begin(), image.r.end(), static_cast<float>(scene.background.x()));
  std::fill(image.g.begin(), image.g.end(), static_cast<float>(scene.background.y()));
  std::fill(image.b.begin(), image.b.end(), static_cast<float>(scene.background.z()));
  if (job.visibility == model::Visibility::raster)
    render_raster(sc, job, image, counts);
  else
    render_raycast(sc, job, image, counts);
  return image;
}

}  // namespace shadeproof::reference

// Explicit instantiation for one scalar type, one per translation unit.
#define SHADEPROOF_INSTANTIATE_RENDER_AT(S)                                            \
  template shadeproof::model::Image shadeproof::reference::render_at<S>(              \
      const shadeproof::model::Scene&, const shadeproof::reference::Job&,             \
      shadeproof::reference::JobCounts&);
