// Benchmarks of the fast path: whole frames (the two 1920×1080 performance scenes and the
// standard 256×256 scenes; the two modes' frames also interleaved, for their ratio), the
// shading kernel per model and light count on every target against the FMA peak measured in
// the same run, the set-up stages, binning, and each tile pass alone (rasterization, shading,
// the store).
//   fast_bench --benchmark_out=fast.json --benchmark_out_format=json
#include "backend.hpp"
#include "frame.hpp"
#include "scenes.hpp"
#include "tile.hpp"

#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <benchmark/benchmark.h>

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <random>
#include <thread>

namespace shadeproof::fast::bench {
namespace {

using detail::Backend;

// Flops per pixel-light of the Blinn kernel with an attenuated point light (n = 40), per mode,
// counted from the operations it executes (an FMA is 2; add, multiply, sqrt, div, min/max,
// compare and select 1; conversions, bit operations on exponents and shuffles not counted;
// an operation on double lanes counts for the two halves, so one per pixel).
// Accurate 84: S − P in double 3, N·(S − P) and |S − P|² in double 5 each; the range test of
// |S − P|² 2; |S − P| 1; attenuation 6; N·L (the guards, the lengths' product and the
// division) 6; Lambert and the ambient/diffuse terms 7; W = |S − P|·V + (S − P) 6;
// δ = |ℓN − W|²/(2‖W‖²) 19; the power 10 (compare and two selects, 1 − δ, six products in
// double; its δ ≥ 1 test also zeroes N·H ≤ 0); N·L > 0 with its select 2; the specular terms
// 6 and the sum 6.
// Fast 95: S − P 9; its normalisation with the length 17; attenuation 11; N·L 5; Lambert and
// the terms 7; L + V 3, H = (L + V)/‖L + V‖ 14 (no guard for L + V = 0), N·H 5; δ 1; the
// power 9 (the floor's compare and select, which also zero N·H ≤ 0, 1 − δ, six products in
// float); N·L > 0 with its select 2; the terms 6 and the sum 6.
constexpr double kBlinnFlopsAccurate = 84;
constexpr double kBlinnFlopsFast = 95;

// This thread's CPU time in seconds: the peak is then measured like the kernel's rate (CPU
// time), not shortened by whatever else the machine is running.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double fma_peak_flops(const Backend& b) {  // one thread, flops per CPU second
  const std::size_t iterations = 20'000'000;
  b.fma_peak_loop(1000);
  const double t0 = thread_seconds();
  benchmark::DoNotOptimize(b.fma_peak_loop(iterations));
  const double s = thread_seconds() - t0;
  return 2.0 * 8 * static_cast<double>(b.lanes) * static_cast<double>(iterations) / s;
}

void BM_FmaPeak(benchmark::State& state, Target target) {
  const Backend* b = detail::backend_for(target);
  for (auto _ : state) benchmark::DoNotOptimize(b->fma_peak_loop(1'000'000));
  state.counters["flops"] = benchmark::Counter(
      2.0 * 8 * static_cast<double>(b->lanes) * 1e6 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.SetLabel(b->name);
}

// The shading kernel alone over 4096 varied points, per target, model and light count.
void BM_ShadeKernel(benchmark::State& state, Target target, detail::SpecKind spec,
                    bool accurate) {
  const Backend* b = detail::backend_for(target);
  const int lights = static_cast<int>(state.range(0));
  model::Scene scene = sphere_scene(lights);
  detail::Frame f =
      detail::prepare_frame(scene, accurate ? Mode::accurate : Mode::fast, &b->vertices);
  detail::Draw& draw = f.draws[0];
  draw.params.spec = spec;
  draw.key.spec = spec;
  // The points as the rasterizer queues them: a triangle's points share its anchor and
  // differ by their offsets; groups of 512 here (scene (a), 8 lights: 97.7% of the kernel's
  // 16-lane vectors hold one anchor, ~31 vectors per anchor).
  const std::size_t n = 4096, group = 512;
  std::vector<float> data(12 * n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  float anchor[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const float x = u(rng), y = u(rng), z = 1.5f - 0.3f * std::abs(u(rng));
    const float p[3] = {x, y, z - 3};  // eye-relative
    if (i % group == 0) std::copy(p, p + 3, anchor);
    for (std::size_t k = 0; k < 3; ++k) {
      data[k * n + i] = anchor[k];
      data[(6 + k) * n + i] = p[k] - anchor[k];
    }
    data[3 * n + i] = x, data[4 * n + i] = y, data[5 * n + i] = z;
  }
  const float* in[9];
  float* out[3];
  for (int k = 0; k < 9; ++k) in[k] = data.data() + k * n;
  for (int k = 0; k < 3; ++k) out[k] = data.data() + (9 + k) * n;
  for (auto _ : state) {
    b->shade_points(draw.key, draw.params, n, in, out);
    benchmark::ClobberMemory();
  }
  const double pixel_lights = static_cast<double>(n) * lights * static_cast<double>(state.iterations());
  state.counters["pixel_lights/s"] = benchmark::Counter(pixel_lights, benchmark::Counter::kIsRate);
  if (spec == detail::SpecKind::blinn) {
    static std::map<Target, double> peak;
    if (!peak.count(target)) peak[target] = fma_peak_flops(*b);
    const double flops = accurate ? kBlinnFlopsAccurate : kBlinnFlopsFast;
    state.counters["fma_peak_fraction"] = benchmark::Counter(
        pixel_lights * flops / peak[target], benchmark::Counter::kIsRate);
  }
  state.SetLabel(std::string(b->name) + " " + detail::kernel_name(draw.key));
}

void BM_Frame(benchmark::State& state, const model::Scene& scene, Mode mode, bool generic) {
  Options o;
  o.mode = mode;
  o.generic_kernel = generic;
  o.threads = static_cast<int>(state.range(0));
  Log log;
  // Image and working memory reused: the frame, not the allocation of its buffers, is measured.
  model::Image image;
  Renderer renderer;
  renderer.render_into(scene, o, image, &log);  // warm-up: first touch of every buffer
  for (auto _ : state) {
    renderer.render_into(scene, o, image, &log);
    benchmark::DoNotOptimize(image.r.data());
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["pixels/s"] = benchmark::Counter(static_cast<double>(log.covered_pixels) * frames,
                                                  benchmark::Counter::kIsRate);
  state.counters["pixel_lights/s"] = benchmark::Counter(
      static_cast<double>(log.covered_pixels * scene.lights.size()) * frames,
      benchmark::Counter::kIsRate);
  state.counters["triangles/s"] = benchmark::Counter(static_cast<double>(log.triangles) * frames,
                                                     benchmark::Counter::kIsRate);
  state.SetLabel(log.target + (generic ? " generic" : " specialised"));
}

// The two modes' frames of one scene interleaved frame by frame (accurate then fast, then
// fast then accurate, …), each with its own Renderer after a warm-up frame: the machine's
// speed drifts by more than the modes differ, and a drift slows both alike here. The time is
// both frames'; the counters give each mode's mean frame and accurate ÷ fast, the ratio of
// their total times. The dispatched target, or (BM_ModeRatio/…/TARGET) a given one.
void BM_ModeRatio(benchmark::State& state, const model::Scene& scene, Target target) {
  Options o[2];
  o[0].mode = Mode::accurate;
  o[1].mode = Mode::fast;
  o[0].target = o[1].target = target;
  model::Image image[2];
  Renderer renderer[2];
  Log log;
  for (int m = 0; m < 2; ++m) {
    o[m].threads = static_cast<int>(state.range(0));
    renderer[m].render_into(scene, o[m], image[m], &log);  // warm-up
  }
  state.SetLabel(log.target);
  double total[2] = {0, 0};
  bool accurate_first = true;
  for (auto _ : state) {
    double both = 0;
    for (int k = 0; k < 2; ++k) {
      const int m = accurate_first ? k : 1 - k;
      const auto start = std::chrono::steady_clock::now();
      renderer[m].render_into(scene, o[m], image[m]);
      benchmark::DoNotOptimize(image[m].r.data());
      const std::chrono::duration<double> s = std::chrono::steady_clock::now() - start;
      total[m] += s.count();
      both += s.count();
    }
    accurate_first = !accurate_first;
    state.SetIterationTime(both);
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["accurate_ms"] = 1e3 * total[0] / frames;
  state.counters["fast_ms"] = 1e3 * total[1] / frames;
  state.counters["accurate_over_fast"] = total[0] / total[1];
}

// The set-up stages in double: frame (vertices, normals), triangles, binning (the vertex
// colours zeroed, not lit), by the vertex and set-up kernels of b (the dispatched target's by
// default).
void set_up(const model::Scene& scene, detail::Frame& f,
            const Backend& b = detail::dispatched_backend()) {
  detail::prepare_frame(scene, Mode::accurate, f, &b.vertices);
  for (auto& d : f.draws) {
    d.vertex_colors.assign(d.vertices.size(), {0, 0, 0});
    d.colours_finite = true;
  }
  detail::setup_triangles(f, b.frame_set_up_batch(), &b.vertices);
  detail::bin_triangles(f);
}

// The set-up stages, all threads, the frame reused as Renderer does: the dispatched target's
// kernels, or (BM_Setup/…/TARGET) a given target's.
void BM_Setup(benchmark::State& state, const model::Scene& scene, const Backend* backend) {
  const Backend& b = backend != nullptr ? *backend : detail::dispatched_backend();
  detail::Frame f;
  set_up(scene, f, b);  // warm-up: first touch of every buffer
  for (auto _ : state) {
    set_up(scene, f, b);
    benchmark::DoNotOptimize(f.bin_items.data());
  }
  state.counters["triangles/s"] = benchmark::Counter(
      static_cast<double>(model::primitive_count(scene)) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.SetLabel(b.name);
}

// Binning alone: the frame set up once, then bin_triangles repeated.
void BM_Binning(benchmark::State& state, const model::Scene& scene) {
  detail::Frame f;
  set_up(scene, f);  // warm-up: first touch of the bins
  for (auto _ : state) {
    detail::bin_triangles(f);
    benchmark::DoNotOptimize(f.bin_items.data());
  }
  state.counters["triangles/s"] = benchmark::Counter(
      static_cast<double>(f.counters.set_up) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

const char* tile_pass_name(detail::TilePass pass) {
  switch (pass) {
    case detail::TilePass::visibility: return "visibility";
    case detail::TilePass::visibility_and_shading: return "visibility+shading";
    case detail::TilePass::store: return "store";
  }
  return "?";
}

// One pass of every tile alone (the dispatched target, all threads, fast mode): the
// rasterization (visibility: spans, depth, depth test), the rasterization with the shading
// pass (interpolation, the queue and the kernel), or the store of the tiles into the image.
// The frame is set up and binned once, outside the loop.
void BM_TilePass(benchmark::State& state, const model::Scene& scene, detail::TilePass pass) {
  const Backend& b = detail::dispatched_backend();
  detail::Workspace w;
  tbb::task_arena arena(static_cast<int>(state.range(0)));
  model::Image image;
  arena.execute([&] {
    detail::prepare_frame(scene, Mode::fast, w.frame, &b.vertices);
    b.light_vertices(w.frame);
    detail::setup_triangles(w.frame, b.frame_set_up_batch(), &b.vertices);
    detail::bin_triangles(w.frame);
    image.resize(w.frame.width, w.frame.height);
    b.tile_pass(w, image, detail::TilePass::visibility_and_shading);  // warm-up
    b.tile_pass(w, image, pass);
  });
  for (auto _ : state) {
    arena.execute([&] { b.tile_pass(w, image, pass); });
    benchmark::DoNotOptimize(image.r.data());
  }
  state.counters["pixels/s"] = benchmark::Counter(
      static_cast<double>(image.pixel_count()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.SetLabel(b.name);
}

void register_all() {
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  benchmark::AddCustomContext("fast_target", detail::dispatched_backend().name);
  benchmark::AddCustomContext("fast_threads", std::to_string(threads));
  static const model::Scene one = sphere_scene(1), eight = sphere_scene(8),
                            tiny = tiny_triangles_scene(), diffuse = diffuse_sphere_scene();
  for (Mode mode : {Mode::accurate, Mode::fast}) {
    const std::string m = mode == Mode::accurate ? "accurate" : "fast";
    benchmark::RegisterBenchmark(("BM_Frame/sphere_1_light/" + m).c_str(), BM_Frame, one, mode, false)
        ->Arg(threads)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Frame/sphere_8_lights/" + m).c_str(), BM_Frame, eight, mode, false)
        ->Arg(threads)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Frame/tiny_triangles/" + m).c_str(), BM_Frame, tiny, mode, false)
        ->Arg(threads)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
  }
  for (const auto& [name, scene] : {std::pair{"sphere_1_light", &one}, {"sphere_8_lights", &eight},
                                     {"tiny_triangles", &tiny}})
    benchmark::RegisterBenchmark(("BM_ModeRatio/" + std::string(name)).c_str(), BM_ModeRatio,
                                 *scene, Target::automatic)
        ->Arg(threads)->UseManualTime()->Unit(benchmark::kMillisecond);
  // Specialised against the generic all-features kernel.
  for (bool generic : {false, true}) {
    const std::string g = generic ? "generic" : "specialised";
    benchmark::RegisterBenchmark(("BM_Kernels/diffuse_sphere/" + g).c_str(), BM_Frame, diffuse,
                                 Mode::accurate, generic)
        ->Arg(threads)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Kernels/sphere_8_lights/" + g).c_str(), BM_Frame, eight,
                                 Mode::accurate, generic)
        ->Arg(threads)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("BM_Setup/sphere", BM_Setup, one, nullptr)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Setup/tiny_triangles", BM_Setup, tiny, nullptr)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Binning/sphere", BM_Binning, one)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Binning/tiny_triangles", BM_Binning, tiny)->Unit(benchmark::kMillisecond);
  for (detail::TilePass pass : {detail::TilePass::visibility,
                                detail::TilePass::visibility_and_shading, detail::TilePass::store})
    for (const auto& [name, scene] : {std::pair{"sphere_1_light", &one}, {"tiny_triangles", &tiny}})
      benchmark::RegisterBenchmark(
          ("BM_TilePass/" + std::string(name) + "/" + tile_pass_name(pass)).c_str(), BM_TilePass,
          *scene, pass)
          ->Arg(threads)->UseRealTime()->Unit(benchmark::kMillisecond);
  using detail::SpecKind;
  for (Target t : supported_targets()) {
    const std::string tn = target_name(t);
    benchmark::RegisterBenchmark(("BM_FmaPeak/" + tn).c_str(), BM_FmaPeak, t);
    benchmark::RegisterBenchmark(("BM_Setup/tiny_triangles/" + tn).c_str(), BM_Setup, tiny,
                                 detail::backend_for(t))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ModeRatio/sphere_8_lights/" + tn).c_str(), BM_ModeRatio,
                                 eight, t)
        ->Arg(threads)->UseManualTime()->Unit(benchmark::kMillisecond);
    for (SpecKind spec : {SpecKind::none, SpecKind::phong, SpecKind::blinn,
                          SpecKind::ct_beckmann_schlick, SpecKind::ct_ggx_exact})
      for (bool accurate : {true, false})
        benchmark::RegisterBenchmark(("BM_ShadeKernel/" + tn + "/" + detail::spec_kind_name(spec) +
                                      (accurate ? "/accurate" : "/fast")).c_str(),
                                     BM_ShadeKernel, t, spec, accurate)
            ->Arg(1)->Arg(8);
  }
#ifdef SHADEPROOF_SCENE_DIR
  static std::vector<model::Scene> standard;
  for (const auto& e : std::filesystem::directory_iterator(SHADEPROOF_SCENE_DIR))
    if (e.path().extension() == ".json" && e.path().filename() != "gate.json") {
      model::Scene s = model::load_scene(e.path().string());
      if (!model::needs_raycast(s)) standard.push_back(std::move(s));
    }
  for (const auto& s : standard)
    benchmark::RegisterBenchmark(("BM_Standard/" + s.name).c_str(), BM_Frame, s, Mode::accurate, false)
        ->Arg(threads)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
#endif
}

}  // namespace
}  // namespace shadeproof::fast::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  shadeproof::fast::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
