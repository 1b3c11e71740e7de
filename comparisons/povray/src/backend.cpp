// available, render, run_sdl: the POV-Ray process around the exported SDL.
#include "mapping.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/interrupt.hpp"
#include "shadeproof/model/process.hpp"
#include "shadeproof/model/png_io.hpp"
#include "shadeproof/model/temp_dir.hpp"
#include "shadeproof/povray/povray_runner.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace shadeproof::povray {
namespace {

namespace fs = std::filesystem;

// The lowest exposure render() uses, 2^-kMaxExposure: values up to 2^30 ≈ 1.07e9 are read from
// 16-bit PNGs (at most 31 runs of ~0.7 s each); beyond, from POV-Ray's half-float EXR.
constexpr int kMaxExposure = 30;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The last lines of POV-Ray's stderr: its banner comes first, the error last.
std::string tail(const std::string& text, std::size_t max_chars = 2000) {
  return text.size() <= max_chars ? text : "…" + text.substr(text.size() - max_chars);
}

using model::TempDir;

// POV-Ray runs in its own temporary directory, its output captured there.
model::ProcessOptions process_options(const fs::path& dir, double time_limit) {
  model::ProcessOptions o;
  o.directory = dir.string();
  o.stdout_path = (dir / "stdout.txt").string();
  o.stderr_path = (dir / "stderr.txt").string();
  o.time_limit_seconds = time_limit;
  return o;
}

std::string first_line_with(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(what) != std::string::npos) return line;
  return {};
}

// Coverage from POV-Ray's alpha (+UA, background transmit 1): A > 0 → covered. Alpha is
// exactly 0 where the camera ray misses and 1 on opaque hits (PovrayFacts.Alpha…); a value
// strictly between means a ray continuing through a transmitting surface reached the
// background (POV-Ray's transmitted rays do not see no_image objects, so the enclosing
// environment sphere does not catch them): the camera ray did hit (a miss is exactly 0), but
// a glass pixel's alpha is no coverage one can trust in general: returns how many pixels had
// one. There POV-Ray's straight colour is multiplied by A: the colour over a
// black background, i.e. env = 0 for the transmitted ray. A missing alpha channel is taken
// as covered everywhere and counted as partial.
// With steps (render's exposures), a partial pixel's step doubles: its straight value is off by
// up to half its step and its 16-bit alpha by half of 1/65535 (which, times a straight value of
// at most the exposure's full scale, is up to half the step again), so A·value is off by up to
// one step, half of twice the step.
std::size_t alpha_to_coverage(model::Image& image) {
  if (image.coverage.size() != image.pixel_count()) {
    image.coverage.assign(image.pixel_count(), 1.0f);
    return image.pixel_count();
  }
  std::size_t partial = 0;
  for (std::size_t k = 0; k < image.pixel_count(); ++k) {
    float& a = image.coverage[k];
    if (a != 0.0f && a != 1.0f) {
      ++partial;
      image.r[k] *= a;
      image.g[k] *= a;
      image.b[k] *= a;
      if (image.has_step()) {
        for (auto& step : image.step) step[k] *= 2.0f;
      }
    }
    a = a > 0.0f ? 1.0f : 0.0f;
  }
  return partial;
}


// POV-Ray writes colour 0 where alpha is 0 (straight alpha); our images hold the background
// colour there. It is the scene's background rounded as POV-Ray's 16-bit output rounds
// (round(v·65535)/65535, PovrayFacts.SixteenBitPngIsLinearRoundedToNearestStep) for values
// in [0, 1]; above 1 the value itself rounded to float (POV-Ray's half EXR would be coarser).
void fill_background(model::Image& image, const model::Vec3& background) {
  float value[3];
  for (int c = 0; c < 3; ++c) {
    const double v = background[c];
    value[c] = v >= 0 && v <= 1 ? static_cast<float>(std::nearbyint(v * 65535.0) / 65535.0)
                                : static_cast<float>(v);
  }
  for (std::size_t k = 0; k < image.pixel_count(); ++k) {
    if (image.coverage[k] != 0.0f) continue;
    image.r[k] = value[0];
    image.g[k] = value[1];
    image.b[k] = value[2];
  }
}

}  // namespace

model::Scene at_exposure(const model::Scene& scene, int k) {
  model::Scene exposed = scene;
  const double f = std::ldexp(1.0, -k);
  for (auto& light : exposed.lights) {
    light.ambient *= f;
    light.diffuse *= f;
    light.specular *= f;
  }
  exposed.global_ambient *= f;
  for (auto& material : exposed.materials) material.emission *= f;
  exposed.background *= f;
  auto& e = exposed.environment;
  for (model::Color* c : {&e.zenith, &e.horizon, &e.ground, &e.checker}) *c *= f;
  return exposed;
}

std::vector<TermClass> classify(const model::Scene& scene) {
  return detail::map_scene(scene).terms;
}

std::vector<std::string> povray_arguments(const Options& options, int width, int height,
                                          OutputFormat format) {
  const bool png = format == OutputFormat::png16;
  return {options.executable, "-D", "-A", "-V", "-GD", "-GR", "-GS",
          "+W" + std::to_string(width), "+H" + std::to_string(height),
          png ? "+FN16" : "+FE", "File_Gamma=1.0", "Output_Alpha=on", "+Iscene.pov",
          png ? "+Oout.png" : "+Oout.exr"};
}

bool available(const Options& options, std::string* why) {
  auto fail = [&](std::string reason) {
    if (why) *why = std::move(reason);
    return false;
  };
  TempDir dir("shadeproof-povray");
  const auto result = model::run_process(
      {options.executable, "--version"},
      process_options(dir.path(), std::min(options.timeout_seconds, 30.0)));
  if (!result.started) return fail(options.executable + ": " + result.start_error);
  if (result.timed_out) return fail(options.executable + " --version did not finish");
  const std::string text = read_text(dir.path() / "stderr.txt") + read_text(dir.path() / "stdout.txt");
  const std::string line = first_line_with(text, "POV-Ray 3.7");
  if (result.exit_code != 0 || line.empty())
    return fail(options.executable + " --version: not POV-Ray 3.7 (exit " +
                std::to_string(result.exit_code) + "): " + tail(text, 300));
  if (why) *why = line;
  return true;
}

namespace {

// One POV-Ray run: the image as POV-Ray wrote it, its alpha in `coverage` untouched.
model::Image run_povray(const std::string& sdl, int width, int height, OutputFormat format,
                        const Options& options, Log* log) {
  TempDir dir("shadeproof-povray");
  if (options.keep_files) dir.keep();
  {
    std::ofstream out(dir.path() / "scene.pov", std::ios::binary);
    out << sdl;
    if (!out) throw model::IoError((dir.path() / "scene.pov").string() + ": cannot write");
  }
  const auto args = povray_arguments(options, width, height, format);
  const auto result = model::run_process(args, process_options(dir.path(), options.timeout_seconds));
  const std::string err = read_text(dir.path() / "stderr.txt");
  if (log) {
    log->command.clear();
    for (const auto& a : args) log->command += (log->command.empty() ? "" : " ") + a;
    log->output_format = format == OutputFormat::png16 ? "png16" : "exr-half";
    log->seconds = result.seconds;
    log->stderr_text = err;
    log->directory = dir.path().string();
  }
  if (!result.started)
    throw model::BackendUnavailable(options.executable + ": cannot start: " + result.start_error);
  if (result.timed_out)
    throw model::IoError(options.executable + ": killed after " +
                         std::to_string(options.timeout_seconds) + " s (time limit); stderr: " +
                         tail(err));
  const fs::path image_path = dir.path() / (format == OutputFormat::png16 ? "out.png" : "out.exr");
  if (result.exit_code != 0 || !fs::exists(image_path)) {
    throw model::IoError(options.executable + " failed (" +
                         (result.signal ? "signal " + std::to_string(result.signal)
                                        : "exit " + std::to_string(result.exit_code)) +
                         "): " + tail(err));
  }
  model::Image image = format == OutputFormat::png16
                           ? model::read_png(image_path.string(), model::PngEncoding::kLinear)
                           : model::read_exr(image_path.string());
  if (image.width != width || image.height != height)
    throw model::IoError(image_path.string() + ": POV-Ray wrote " + std::to_string(image.width) +
                         "×" + std::to_string(image.height) + ", not " + std::to_string(width) +
                         "×" + std::to_string(height));
  return image;  // read_png/read_exr put POV-Ray's alpha into the coverage channel as it is
}

// Coverage, id, depth and metadata of an image read by run_povray.
void finish_image(model::Image& image, const std::string& format) {
  const std::size_t partial = alpha_to_coverage(image);
  image.id.assign(image.pixel_count(), 0u);
  image.depth.assign(image.pixel_count(), std::numeric_limits<float>::infinity());
  image.metadata["shadeproof:coverage"] = partial == 0 ? "alpha" : "unknown";
  if (partial != 0) image.metadata["shadeproof:povray_partial_alpha"] = std::to_string(partial);
  image.metadata["shadeproof:povray_format"] = format;
}

}  // namespace

model::Image run_sdl(const std::string& sdl, int width, int height, OutputFormat format,
                     const Options& options, Log* log) {
  model::Image image = run_povray(sdl, width, height, format, options, log);
  finish_image(image, format == OutputFormat::png16 ? "png16" : "exr-half");
  return image;
}

model::Image render(const model::Scene& scene, const Options& options, Log* log) {
  const detail::Mapping mapping = detail::map_scene(scene);
  if (log) log->terms = mapping.terms;
  for (const auto& term : mapping.terms) {
    if (term.fidelity == Fidelity::not_expressible)
      throw model::NotExpressible("povray: " + term.term + ": " + term.why);
  }
  if (options.check_version) {
    std::string version;
    if (!available(options, &version)) throw model::BackendUnavailable("povray: " + version);
    if (log) log->version = version;
  }
  // Exposures 2^0, 2^-1, 2^-2, …, 16-bit PNG each (step 1/65535), until no covered value
  // clips; each value is read from the first exposure where it is below 1 (the largest it is
  // there), so a value in [2^(k−1), 2^k) is known to half of 2^k/65535: its step. Values still
  // clipped at kMaxExposure (beyond 2^kMaxExposure) come from POV-Ray's half-float EXR at that
  // exposure, their step the half's ulp.
  const int w = scene.camera.width, h = scene.camera.height;
  model::Image image = run_povray(export_sdl(scene), w, h, OutputFormat::png16, options, log);
  const std::size_t n = image.pixel_count();
  const std::array<model::Channel<float>*, 3> planes = {&image.r, &image.g, &image.b};
  const float png_step = static_cast<float>(1.0 / 65535.0);
  std::vector<std::size_t> clipped;  // 3·pixel + channel, covered and read as 1 (code 65535)
  for (std::size_t c = 0; c < 3; ++c) {
    image.step[c].assign(n, png_step);
    for (std::size_t k = 0; k < n; ++k)
      if (image.coverage[k] != 0.0f && (*planes[c])[k] >= 1.0f) clipped.push_back(3 * k + c);
  }
  auto add_log = [&](const Log& more) {
    if (!log) return;
    log->command += "; " + more.command;
    log->seconds += more.seconds;
    log->stderr_text += more.stderr_text;
  };
  // Renders exposure 2^-k in `format` and takes from it every clipped value that `take`
  // accepts (its value and step at that exposure, times 2^k); the others stay clipped.
  auto read_exposure = [&](int k, OutputFormat format, auto take) {
    Log more;
    const model::Image next = run_povray(export_sdl(at_exposure(scene, k)), w, h, format,
                                         options, log ? &more : nullptr);
    add_log(more);
    const std::array<const model::Channel<float>*, 3> next_planes = {&next.r, &next.g, &next.b};
    const float scale = std::ldexp(1.0f, k);  // exact: a power of two
    std::vector<std::size_t> still;
    for (const std::size_t i : clipped) {
      const std::size_t p = i / 3, c = i % 3;
      const float v = (*next_planes[c])[p];
      float step = 0.0f;
      if (!take(v, step)) {
        still.push_back(i);
        continue;
      }
      (*planes[c])[p] = v * scale;
      image.step[c][p] = step * scale;
    }
    clipped = std::move(still);
  };
  int exposure = 0;
  while (!clipped.empty() && exposure < kMaxExposure) {
    // v = code/65535 rounded to float; 1 is the clipped code 65535.
    read_exposure(++exposure, OutputFormat::png16, [&](float v, float& step) {
      step = png_step;
      return v < 1.0f;
    });
  }
  const std::size_t from_exr = clipped.size();
  if (!clipped.empty()) {
    read_exposure(exposure, OutputFormat::exr, [](float v, float& step) {
      // A half in [2^(e−1), 2^e) lies on a grid of 2^(e−11); +inf has no step (0: any
      // difference from it fails).
      int e = 0;
      std::frexp(v, &e);
      step = std::isfinite(v) ? std::ldexp(1.0f, e - 11) : 0.0f;
      return true;
    });
  }
  finish_image(image, from_exr > 0 ? "png16-exposures+exr-half" : "png16-exposures");
  image.metadata["shadeproof:povray_exposures"] = std::to_string(exposure + 1);
  if (from_exr > 0) image.metadata["shadeproof:povray_exr_values"] = std::to_string(from_exr);
  if (log) {
    log->output_format = image.metadata["shadeproof:povray_format"] +
                         (exposure == 0 ? std::string(" (1 exposure)")
                                        : " (" + std::to_string(exposure + 1) +
                                              " exposures, 2^0 to 2^-" +
                                              std::to_string(exposure) + ")");
  }
  fill_background(image, scene.background);
  return image;
}

}  // namespace shadeproof::povray
