// render(): the frame in order — set-up (double), per-vertex lighting (SIMD), triangle
// set-up and binning (double), then the tiles (SIMD, threads).
#include "shadeproof/fast/fast_renderer.hpp"

#include "backend.hpp"
#include "faults.hpp"
#include "frame.hpp"
#include "tile.hpp"

#include "shadeproof/model/errors.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>

#include <tbb/task_arena.h>

namespace shadeproof::fast {

namespace detail {
// The task arena a Renderer runs its frames in, kept from frame to frame: a new arena per frame
// cost 70–100 µs (measured, 2 threads), a fortieth of the 4 ms goal of a 1080p frame; one kept
// costs ~5 µs. Made again when the thread count changes.
struct Arena {
  int threads;
  tbb::task_arena arena;
  explicit Arena(int n) : threads(n), arena(n) {}
};
}  // namespace detail

const char* target_name(Target target) {
  switch (target) {
    case Target::automatic: return "auto";
    case Target::avx3: return "avx3";
    case Target::avx2: return "avx2";
    case Target::sse4: return "sse4";
    case Target::ssse3: return "ssse3";
    case Target::scalar: return "scalar";
  }
  return "?";
}

model::Image render(const model::Scene& scene, const Options& options, Log* log) {
  model::Image image;
  render_into(scene, options, image, log);
  return image;
}

void render_into(const model::Scene& scene, const Options& options, model::Image& image,
                 Log* log) {
  Renderer renderer;
  renderer.render_into(scene, options, image, log);
}

Renderer::Renderer() : workspace_(std::make_unique<detail::Workspace>()) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::render_into(const model::Scene& scene, const Options& options,
                           model::Image& image, Log* log) {
  faults::select_fault_from_environment();  // fault-injection build only; else nothing
  const auto start = std::chrono::steady_clock::now();
  const detail::Backend* backend = detail::backend_for(options.target);
  if (backend == nullptr)
    throw model::NotExpressible(std::string("the fast rasterizer's target '") +
                                target_name(options.target) +
                                "' is not supported by this CPU or build");
  detail::Frame& frame = workspace_->frame;
  detail::TileCounts counts;
  // Every stage runs in one arena of `threads` threads; none of them depends on the count.
  auto run = [&] {
    detail::prepare_frame(scene, options.mode, frame, &backend->vertices);
    if (options.generic_kernel)
      for (auto& draw : frame.draws) draw.key.generic = true;
    backend->light_vertices(frame);
    detail::setup_triangles(frame, backend->frame_set_up_batch(), &backend->vertices);
    detail::bin_triangles(frame);
    if (image.width != frame.width || image.height != frame.height ||
        image.pixel_count() != static_cast<std::size_t>(frame.width) * frame.height)
      image.resize(frame.width, frame.height);
    backend->render_tiles(*workspace_, image, &counts);
  };
  if (options.threads > 0) {
    if (arena_ == nullptr || arena_->threads != options.threads)
      arena_ = std::make_unique<detail::Arena>(options.threads);
    arena_->arena.execute(run);
  } else {
    run();
  }

  if (log != nullptr) {
    log->target = backend->name;
    log->triangles = frame.counters.triangles;
    log->zero_area_triangles = frame.counters.zero_area;
    log->culled_triangles = frame.counters.culled;
    log->clipped_triangles = frame.counters.clipped;
    log->dropped_triangles = frame.counters.dropped;
    log->covered_pixels = counts.covered;
    log->nonfinite_pixels = counts.nonfinite;
    std::set<std::string> kernels;
    for (const auto& draw : frame.draws) kernels.insert(detail::kernel_name(draw.key));
    log->kernels.assign(kernels.begin(), kernels.end());
    log->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
}

}  // namespace shadeproof::fast
