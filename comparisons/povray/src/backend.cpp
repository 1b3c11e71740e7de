// available, render, run_sdl: the POV-Ray process around the exported SDL.
#include "mapping.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/interrupt.hpp"
#include "shadeproof/model/process.hpp"
#include "shadeproof/model/png_io.hpp"
#include "shadeproof/model/temp_dir.hpp"
#include "shadeproof/povray/povray_runner.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace shadeproof::povray {
namespace {

namespace fs = std::filesystem;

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

model::Image run_sdl(const std::string& sdl, int width, int height, OutputFormat format,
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
  // read_png/read_exr put POV-Ray's alpha into the coverage channel as it is.
  const std::size_t partial = alpha_to_coverage(image);
  image.id.assign(image.pixel_count(), 0u);
  image.depth.assign(image.pixel_count(), std::numeric_limits<float>::infinity());
  image.metadata["shadeproof:coverage"] = partial == 0 ? "alpha" : "unknown";
  if (partial != 0) image.metadata["shadeproof:povray_partial_alpha"] = std::to_string(partial);
  image.metadata["shadeproof:povray_format"] = format == OutputFormat::png16 ? "png16" : "exr-half";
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
  // 16-bit PNG (step 1/65535) when no value can exceed 1. Otherwise both: the PNG where it did
  // not clip (code < 65535), POV-Ray's half-float EXR (relative step 2^-11, ~60× coarser)
  // only where it did: the finest value POV-Ray can give for every pixel, for one extra run.
  const std::string sdl = export_sdl(scene);
  const int w = scene.camera.width, h = scene.camera.height;
  model::Image image = run_sdl(sdl, w, h, OutputFormat::png16, options, log);
  if (detail::value_bound(scene) > 1.0) {
    Log exr_log;
    const model::Image exr = run_sdl(sdl, w, h, OutputFormat::exr, options, log ? &exr_log : nullptr);
    std::size_t from_exr = 0;
    for (auto [png_channel, exr_channel] :
         {std::pair{&image.r, &exr.r}, std::pair{&image.g, &exr.g}, std::pair{&image.b, &exr.b}}) {
      for (std::size_t k = 0; k < png_channel->size(); ++k) {
        // 65535/65535 is the only code read as 1; uncovered pixels take the background below.
        if ((*png_channel)[k] < 1.0f || image.coverage[k] == 0.0f) continue;
        (*png_channel)[k] = (*exr_channel)[k];
        ++from_exr;
      }
    }
    image.metadata["shadeproof:povray_format"] = "png16+exr-half";
    image.metadata["shadeproof:povray_exr_values"] = std::to_string(from_exr);
    if (log) {
      log->output_format = "png16+exr-half";
      log->command += "; " + exr_log.command;
      log->seconds += exr_log.seconds;
      log->stderr_text += exr_log.stderr_text;
    }
  }
  fill_background(image, scene.background);
  return image;
}

}  // namespace shadeproof::povray
