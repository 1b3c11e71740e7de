// The fast path: a float32 SIMD rasterizer (Google Highway, dispatched at run time) for the
// scenes a rasterizer can express. It reads only the scene model; it shares no formula code
// with reference/ (the oracle must not share code with what it checks).
#pragma once

#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shadeproof::fast {
namespace detail {
struct Workspace;
struct Arena;
}

enum class Mode { accurate, fast };
// automatic: the best target this CPU supports; scalar: Highway's portable fallback.
enum class Target { automatic, avx3, avx2, sse4, ssse3, scalar };

struct Options {
  Mode mode = Mode::accurate;
  Target target = Target::automatic;
  int threads = 0;  // 0: all hardware threads
  // Run the one all-features kernel instead of the kernels specialised per draw (the
  // benchmarks' baseline; the image agrees to rounding).
  bool generic_kernel = false;
};

struct Log {
  std::string target;  // the Highway target that ran, e.g. "AVX3"
  std::uint64_t triangles = 0;
  std::uint64_t zero_area_triangles = 0;
  std::uint64_t culled_triangles = 0;
  std::uint64_t clipped_triangles = 0;
  std::uint64_t dropped_triangles = 0;
  std::uint64_t covered_pixels = 0;
  std::uint64_t nonfinite_pixels = 0;
  double seconds = 0.0;
  std::vector<std::string> kernels;  // the specialised shading kernels used
  std::vector<std::string> notes;
};

// Throws model::NotExpressible naming what the scene lacks (analytic spheres, `trace`), or
// when the requested target is not supported by this CPU.
model::Image render(const model::Scene& scene, const Options& options, Log* log = nullptr);
// The same into an existing image, whose buffers are reused when its size already matches
// (every pixel and channel is written; metadata is left alone). For repeated frames, where a
// fresh 1080p image costs its page faults on every call.
void render_into(const model::Scene& scene, const Options& options, model::Image& image,
                 Log* log = nullptr);

// Renders frame after frame with the same working memory: the set-up's vectors, the bins and
// one tile scratch per thread are kept between calls (cleared, never shrunk), so a repeated
// frame allocates nothing and takes no page faults; so is the task arena of Options::threads
// (while the count stays the same). One frame at a time per Renderer; the images are the same
// as render()'s.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  // As fast::render_into, with this renderer's working memory.
  void render_into(const model::Scene& scene, const Options& options, model::Image& image,
                   Log* log = nullptr);

 private:
  std::unique_ptr<detail::Workspace> workspace_;
  std::unique_ptr<detail::Arena> arena_;  // when Options::threads > 0
};

// The targets this build can run on this CPU, best first (always ends with scalar).
std::vector<Target> supported_targets();
const char* target_name(Target target);

}  // namespace shadeproof::fast
