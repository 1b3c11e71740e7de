// llvmpipe, the speed peer: the fast path's 1920×1080 benchmark scenes (fast/bench/scenes.cpp)
// drawn by Mesa's llvmpipe exactly as the Mesa backend draws them (choose_programs: its GLSL
// per-pixel lighting for the Phong-shaded spheres, fixed-function lighting for the Gouraud
// grid) and by the fast path in both modes, the three frames alternating in one run.
//   mesa_bench --benchmark_repetitions=5 --benchmark_min_time=2
//       --benchmark_report_aggregates_only=true
//
// llvmpipe draws in this process through a FrameSession (gl_frame.hpp): one OSMesa context,
// the vertices uploaded once, the programs compiled once, one untimed frame (llvmpipe compiles
// each shader variant on first use). GALLIUM_DRIVER and LP_NUM_THREADS are set in main(),
// before the first context is made: Mesa reads them then, once per process.
#include "gl_frame.hpp"
#include "scenes.hpp"

#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/mesa/mesa_backend.hpp"
#include "shadeproof/model/errors.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

namespace shadeproof::mesa::bench {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

// The llvmpipe session of the scene being measured, one at a time: Google Benchmark calls a
// benchmark's function several times (to size the run, then once per repetition), and making
// the grid's session (a million triangles built, uploaded and drawn once) takes seconds.
// Throws what the backend would refuse the scene with.
detail::FrameSession& session_for(const model::Scene& scene) {
  static const model::Scene* current = nullptr;
  static std::unique_ptr<detail::FrameSession> session;
  if (current != &scene) {
    current = nullptr;
    session.reset();
    const Options options;  // llvmpipe, shadeproof's own programs
    for (const TermClass& term : classify(scene, options))
      if (term.fidelity == Fidelity::not_expressible)
        throw model::NotExpressible("mesa: " + term.term + ": " + term.why);
    Log log;
    session = std::make_unique<detail::FrameSession>(scene, choose_programs(scene, options),
                                                     detail::UserShader{},
                                                     detail::UserShader{}, log);
    current = &scene;
  }
  return *session;
}

// The session, or nullptr with the benchmark skipped and why.
detail::FrameSession* session_or_skip(benchmark::State& state, const model::Scene& scene) {
  try {
    return &session_for(scene);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

// What a frame counts as items: the spheres' shaded pixels, the grid's triangles.
enum class Items { pixels, triangles };
const char* to_string(Items items) { return items == Items::pixels ? "pixels" : "triangles"; }

void set_items(benchmark::State& state, Items items, const fast::Log& log) {
  const std::size_t per_frame = items == Items::pixels ? log.covered_pixels : log.triangles;
  state.SetItemsProcessed(static_cast<std::int64_t>(per_frame) * state.iterations());
  state.SetLabel(to_string(items));
}

// The fast path's renderer for one mode, warmed up (every buffer touched once).
struct FastFrame {
  fast::Options options;
  fast::Renderer renderer;
  model::Image image;
  fast::Log log;
  FastFrame(const model::Scene& scene, fast::Mode mode) {
    options.mode = mode;
    options.threads = threads();
    renderer.render_into(scene, options, image, &log);
  }
  double seconds(const model::Scene& scene) {
    const auto start = Clock::now();
    renderer.render_into(scene, options, image);
    benchmark::DoNotOptimize(image.r.data());
    return since(start);
  }
};

// llvmpipe, the fast path's fast mode and its accurate mode, frame by frame in rotating order
// (each renderer first, second and third equally often), so that the machine's drift, which
// here exceeds 10% from minute to minute, slows all three alike. The time is the three frames'
// (wall clock); the counters give each renderer's mean frame and llvmpipe's time over the fast
// path's, with llvmpipe's colour read back (glReadPixels, RGBA float: the fast path writes its
// image too) and without (clear, draw, glFinish). Items: one frame's, per iteration of three.
void BM_VsLlvmpipe(benchmark::State& state, const model::Scene& scene, Items items) {
  detail::FrameSession* session = session_or_skip(state, scene);
  if (session == nullptr) return;
  FastFrame fast_mode(scene, fast::Mode::fast), accurate_mode(scene, fast::Mode::accurate);
  std::vector<float> rgba;
  double drawn = 0, read = 0, fast = 0, accurate = 0;  // seconds in all
  int first = 0;
  for (auto _ : state) {
    double frames = 0;
    for (int k = 0; k < 3; ++k) {
      const int renderer = (first + k) % 3;
      const auto start = Clock::now();
      if (renderer == 0) {
        session->draw();
        const double s = since(start);
        session->read_colour(rgba);
        benchmark::DoNotOptimize(rgba.data());
        drawn += s;
        read += since(start) - s;
      } else {
        const double s = (renderer == 1 ? fast_mode : accurate_mode).seconds(scene);
        (renderer == 1 ? fast : accurate) += s;
      }
      frames += since(start);
    }
    first = (first + 1) % 3;
    state.SetIterationTime(frames);
  }
  const double n = static_cast<double>(state.iterations()), llvmpipe = drawn + read;
  state.counters["llvmpipe_ms"] = 1e3 * llvmpipe / n;
  state.counters["llvmpipe_draw_ms"] = 1e3 * drawn / n;
  state.counters["fast_ms"] = 1e3 * fast / n;
  state.counters["accurate_ms"] = 1e3 * accurate / n;
  state.counters["llvmpipe_over_fast"] = llvmpipe / fast;
  state.counters["llvmpipe_over_accurate"] = llvmpipe / accurate;
  state.counters["draw_over_fast"] = drawn / fast;
  state.counters["draw_over_accurate"] = drawn / accurate;
  set_items(state, items, fast_mode.log);
}

// llvmpipe alone: one frame (clear, draw, glFinish), with or without the colour read back.
void BM_Llvmpipe(benchmark::State& state, const model::Scene& scene, Items items,
                 bool read_back) {
  detail::FrameSession* session = session_or_skip(state, scene);
  if (session == nullptr) return;
  std::vector<float> rgba;
  for (auto _ : state) {
    session->draw();
    if (read_back) session->read_colour(rgba);
    benchmark::DoNotOptimize(rgba.data());
  }
  // The items as BM_VsLlvmpipe counts them, from one frame of the fast path.
  fast::Log log;
  model::Image image;
  fast::render_into(scene, {}, image, &log);
  set_items(state, items, log);
}

void register_all() {
  static const model::Scene one = fast::bench::sphere_scene(1),
                            eight = fast::bench::sphere_scene(8),
                            tiny = fast::bench::tiny_triangles_scene();
  const struct {
    const char* name;
    const model::Scene* scene;
    Items items;
  } cases[] = {{"sphere_1_light", &one, Items::pixels},
               {"sphere_8_lights", &eight, Items::pixels},
               {"tiny_triangles", &tiny, Items::triangles}};
  for (const auto& c : cases) {
    const std::string n = c.name;
    benchmark::RegisterBenchmark(("BM_VsLlvmpipe/" + n).c_str(), BM_VsLlvmpipe, *c.scene, c.items)
        ->UseManualTime()->Unit(benchmark::kMillisecond);
    for (bool read_back : {false, true})
      benchmark::RegisterBenchmark(
          ("BM_Llvmpipe/" + n + (read_back ? "/draw+read" : "/draw")).c_str(), BM_Llvmpipe,
          *c.scene, c.items, read_back)
          ->UseRealTime()->Unit(benchmark::kMillisecond);
  }
}

// Mesa reads GALLIUM_DRIVER and LP_NUM_THREADS when this process makes its first context;
// the probe's context is that first one. Exits 2 when llvmpipe is not what Mesa gives.
void choose_llvmpipe() {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  setenv("LP_NUM_THREADS", std::to_string(threads()).c_str(), 1);
  try {
    const Log log = detail::probe_context();
    if (log.renderer.find("llvmpipe") == std::string::npos) {
      std::fprintf(stderr, "mesa_bench: asked Mesa for llvmpipe, got %s\n", log.renderer.c_str());
      std::exit(2);
    }
    benchmark::AddCustomContext("gl_renderer", log.renderer);
    benchmark::AddCustomContext("gl_version", log.version);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mesa_bench: no OSMesa context: %s\n", e.what());
    std::exit(2);
  }
  benchmark::AddCustomContext("threads", std::to_string(threads()) +
                                             " (LP_NUM_THREADS and the fast path's)");
}

}  // namespace
}  // namespace shadeproof::mesa::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  shadeproof::mesa::bench::choose_llvmpipe();
  shadeproof::mesa::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
