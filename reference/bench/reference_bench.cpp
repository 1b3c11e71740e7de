// The reference renderer's cost per pixel-light at each precision: a Phong-shaded UV sphere
// (32 stacks × 64 slices, analytic normals) lit by 8 point lights with polynomial
// attenuation and Blinn highlights, rendered with raster visibility. Items processed are
// covered pixels × lights.
#include "shadeproof/model/primitives.hpp"
#include "shadeproof/render/reference_renderer.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace shadeproof;

model::Scene sphere_scene(int size, int lights) {
  model::Scene scene;
  scene.name = "bench_sphere";
  scene.camera.eye = {0, 0, 3};
  scene.camera.width = size;
  scene.camera.height = size;
  scene.camera.fov_y_deg = 45;
  scene.global_ambient = {0.05, 0.05, 0.05};
  model::Material m;
  m.ambient = {0.1, 0.1, 0.1};
  m.diffuse = {0.7, 0.5, 0.3};
  m.specular = {0.4, 0.4, 0.4};
  m.shininess = 32;
  m.specular_model = model::SpecularModel::blinn;
  scene.materials.push_back(m);
  for (int i = 0; i < lights; ++i) {
    model::Light l;
    const double a = 2.0 * 3.14159265358979 * i / lights;
    l.position = {3 * std::cos(a), 1.0 + 0.25 * i, 3 * std::sin(a) + 2};
    l.diffuse = {0.3, 0.3, 0.3};
    l.specular = {0.2, 0.2, 0.2};
    l.attenuation.form = model::AttenuationForm::polynomial;
    l.attenuation.k0 = 1.0;
    l.attenuation.k1 = 0.05;
    l.attenuation.k2 = 0.01;
    scene.lights.push_back(l);
  }
  model::Object o;
  o.name = "sphere";
  o.source = "uv_sphere";
  o.mesh = model::uv_sphere(1.0, 32, 64);
  o.normals = model::NormalSource::analytic;
  o.shading = model::Shading::phong;
  scene.objects.push_back(o);
  return scene;
}

// Arguments: precision bits, image size, lights.
void BM_ReferencePixelLight(benchmark::State& state) {
  const int bits = static_cast<int>(state.range(0));
  const int size = static_cast<int>(state.range(1));
  const int lights = static_cast<int>(state.range(2));
  const model::Scene scene = sphere_scene(size, lights);
  reference::RenderOptions options;
  options.precision_bits = bits;
  options.visibility = reference::VisibilityRequest::raster;
  std::uint64_t pixel_lights = 0;
  for (auto _ : state) {
    reference::RenderLog log;
    model::Image image = reference::render(scene, options, &log);
    benchmark::DoNotOptimize(image.r.data());
    benchmark::ClobberMemory();
    pixel_lights += log.covered_pixels * static_cast<std::uint64_t>(lights);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(pixel_lights));
  state.SetLabel(std::to_string(bits) + " bits");
}

BENCHMARK(BM_ReferencePixelLight)
    ->ArgNames({"bits", "size", "lights"})
    ->Args({24, 128, 8})
    ->Args({53, 128, 8})
    ->Args({64, 128, 8})
    ->Args({113, 64, 8})
    ->Args({200, 32, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The target scene: 256×256, 8 lights, float128.
BENCHMARK(BM_ReferencePixelLight)
    ->ArgNames({"bits", "size", "lights"})
    ->Args({113, 256, 8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
