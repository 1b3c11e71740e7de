// One Highway target's entry points, as plain function pointers (render.cc fills one per
// compiled target). Callers pick a Backend once per frame; everything per pixel runs inside.
#pragma once

#include "frame.hpp"
#include "tile.hpp"
#include "vertex_math.hpp"

#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/model/image.hpp"

#include <cstddef>

namespace shadeproof::fast::detail {

struct Backend {
  const char* name;  // Highway's target name, e.g. "AVX3"
  // The world transforms and the projection, SIMD over the vertices (vertices-inl.h).
  VertexKernels vertices;
  // Per-vertex (Gouraud) and per-face (flat) lighting, SIMD over the vertices.
  void (*light_vertices)(Frame& frame);
  // Triangle set-up of a batch, SIMD across the triangles (setup-inl.h).
  SetUpBatchFn set_up_batch;
  // Rasterize, shade and store every tile of the workspace's frame, in parallel (in the
  // caller's task arena), with the workspace's per-thread scratch.
  void (*render_tiles)(Workspace& workspace, model::Image& image, TileCounts* counts);
  // One pass of every tile alone, in parallel as render_tiles, for benchmarks.
  void (*tile_pass)(Workspace& workspace, model::Image& image, TilePass pass);
  // The shading kernel of `key` over n points (n a multiple of `lanes`), for benchmarks;
  // in: 9 channels as ShadePoints (shade-inl.h), the offsets may be null.
  void (*shade_points)(const KernelKey& key, const DrawParams& params, std::size_t n,
                       const float* const* in, float* const* out);
  // The row spans of a triangle one vector wide (raster-inl.h's NarrowRowSpans), for tests:
  // rows ya..yb cropped to [xa, xb], the non-empty spans written to out (one per row at most);
  // returns their count, or −1 where the triangle is not narrow enough for that method.
  int (*narrow_row_spans)(const Triangle& tri, int ya, int yb, int xa, int xb, SpanRow* out);
  std::size_t lanes;  // float32 lanes per vector
  double (*fma_peak_loop)(std::size_t iterations);  // returns a value to keep the loop alive
  // What frames set triangles up with (setup_triangles): set_up_batch where a vector holds
  // four doubles or more, else nullptr, the scalar set-up (the same bits). Measured,
  // BM_Setup/tiny_triangles/TARGET, the batch against the scalar set-up: AVX3 15 against
  // 25 ms, AVX2 20.6 against 25.4; with two doubles a vector or one, SSE4 33.8 against
  // 25.5, SSSE3 41.5 against 27.4, the scalar target 33.9 against 28.4.
  SetUpBatchFn frame_set_up_batch() const { return batch_set_up ? set_up_batch : nullptr; }
  bool batch_set_up;
};

// The backend of the target Highway would dispatch to now (respects
// hwy::SetSupportedTargetsForTest).
const Backend& dispatched_backend();
// The backend of an explicit target; nullptr when this CPU or build lacks it.
const Backend* backend_for(Target target);

}  // namespace shadeproof::fast::detail
