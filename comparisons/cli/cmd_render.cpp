// `shadeproof render`: one scene, one backend, one EXR.
#include "command.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene_io.hpp"
#if SHADEPROOF_HAVE_REFERENCE
#include "shadeproof/render/reference_renderer.hpp"
#endif
#if SHADEPROOF_HAVE_FAST
#include "shadeproof/fast/fast_renderer.hpp"
#endif
#if SHADEPROOF_HAVE_POVRAY
#include "shadeproof/povray/povray_backend.hpp"
#endif
#if SHADEPROOF_HAVE_MESA
#include "shadeproof/mesa/mesa_backend.hpp"
#endif

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace shadeproof::cli {
namespace {

struct RenderArgs {
  std::string scene_path;
  std::string output;
  std::string backend = "reference";
  int precision = 113;
  std::string visibility = "auto";
  std::string inputs = "exact";
  bool certify = false;
  int certify_samples = 1024;
  int threads = 0;
  std::string mode = "accurate";
  std::string target = "auto";
  std::uint64_t max_pixels = model::LoadOptions{}.max_pixels;
  std::string povray = "povray";
  double timeout = 120.0;
  std::string gl_driver = "llvmpipe";
  std::string fragment_shader;
  std::string vertex_shader;
  std::string confine;
  bool quiet = false;
};

// Progress on stderr, only when it is a terminal (a log file gets the summary alone).
class Progress {
 public:
  Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}
  void operator()(double fraction) {
    if (!enabled_) return;
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent == last_) return;
    last_ = percent;
    std::fprintf(stderr, "\r%s: %3d%%", label_.c_str(), percent);
    std::fflush(stderr);
  }
  ~Progress() {
    if (enabled_ && last_ >= 0) std::fprintf(stderr, "\r\033[K");
  }

 private:
  std::string label_;
  bool enabled_;
  int last_ = -1;
};

#if SHADEPROOF_HAVE_REFERENCE || SHADEPROOF_HAVE_FAST
std::string counts_line(std::uint64_t triangles, std::uint64_t zero_area, std::uint64_t culled,
                        std::uint64_t clipped, std::uint64_t dropped, std::uint64_t covered,
                        std::uint64_t nonfinite) {
  std::ostringstream out;
  out << triangles << " triangles (" << zero_area << " zero-area skipped, " << culled
      << " culled, " << clipped << " clipped at the near plane, " << dropped << " dropped), "
      << covered << " pixels covered";
  if (nonfinite > 0) out << ", " << nonfinite << " pixels NaN/Inf";
  return out.str();
}

#endif

#if SHADEPROOF_HAVE_REFERENCE
model::Image render_reference(const model::Scene& scene, const RenderArgs& args,
                              std::ostream& log_out, int& exit_code) {
  reference::RenderOptions options;
  options.precision_bits = args.precision;
  options.visibility = args.visibility == "raster"    ? reference::VisibilityRequest::raster
                       : args.visibility == "raycast" ? reference::VisibilityRequest::raycast
                                                      : reference::VisibilityRequest::automatic;
  options.inputs_float32 = args.inputs == "float32";
  options.certify = args.certify;
  options.certify_samples = args.certify_samples;
  options.threads = args.threads;
  Progress progress(scene.name, !args.quiet && isatty(STDERR_FILENO));
  options.progress = [&](double f) { progress(f); };

  reference::RenderLog log;
  model::Image image = reference::render(scene, options, &log);
  const char* visibility = log.visibility == model::Visibility::raster ? "raster" : "raycast";
  log_out << "reference: " << log.scalar << " (" << log.precision_bits << " bits), "
          << visibility << ", inputs " << args.inputs << ", "
          << counts_line(log.triangles, log.zero_area_triangles, log.culled_triangles,
                         log.clipped_triangles, log.dropped_triangles, log.covered_pixels,
                         log.nonfinite_pixels)
          << ", " << log.seconds << " s\n";
  for (const auto& note : log.notes) log_out << "  note: " << note << '\n';

  image.metadata["shadeproof:backend"] = "reference";
  image.metadata["shadeproof:precision"] = std::to_string(log.precision_bits);
  image.metadata["shadeproof:scalar"] = log.scalar;
  image.metadata["shadeproof:visibility"] = visibility;
  image.metadata["shadeproof:inputs"] = args.inputs;
  image.metadata["shadeproof:seconds"] = std::to_string(log.seconds);
  if (args.certify) {
    log_out << "  certify: " << log.certified_pixels << " pixels re-evaluated at "
            << 2 * log.precision_bits << " bits, fewest agreeing bits "
            << log.certify_min_agreeing_bits << ", " << log.certify_mismatches
            << " float32 values differ\n";
    image.metadata["shadeproof:certified_pixels"] = std::to_string(log.certified_pixels);
    image.metadata["shadeproof:certify_min_agreeing_bits"] =
        std::to_string(log.certify_min_agreeing_bits);
    image.metadata["shadeproof:certify_mismatches"] = std::to_string(log.certify_mismatches);
    if (log.certify_mismatches > 0) {
      std::cerr << "error: certification failed: " << log.certify_mismatches
                << " float32 values change at twice the precision; render at more bits\n";
      exit_code = model::kExitFail;
    }
  }
  return image;
}
#endif

#if SHADEPROOF_HAVE_FAST
model::Image render_fast(const model::Scene& scene, const RenderArgs& args,
                         std::ostream& log_out) {
  fast::Options options;
  options.mode = args.mode == "fast" ? fast::Mode::fast : fast::Mode::accurate;
  static const std::map<std::string, fast::Target> targets = {
      {"auto", fast::Target::automatic}, {"avx3", fast::Target::avx3},
        {"avx2", fast::Target::avx2},      {"sse4", fast::Target::sse4},
      {"ssse3", fast::Target::ssse3},    {"scalar", fast::Target::scalar}};
  options.target = targets.at(args.target);
  options.threads = args.threads;
  fast::Log log;
  model::Image image = fast::render(scene, options, &log);
  log_out << "fast: " << log.target << ", mode " << args.mode << ", "
          << counts_line(log.triangles, log.zero_area_triangles, log.culled_triangles,
                         log.clipped_triangles, log.dropped_triangles, log.covered_pixels,
                         log.nonfinite_pixels)
          << ", " << log.seconds << " s\n";
  for (const auto& note : log.notes) log_out << "  note: " << note << '\n';
  image.metadata["shadeproof:backend"] = "fast";
  image.metadata["shadeproof:mode"] = args.mode;
  image.metadata["shadeproof:target"] = log.target;
  image.metadata["shadeproof:precision"] = "24";
  image.metadata["shadeproof:visibility"] = "raster";
  image.metadata["shadeproof:seconds"] = std::to_string(log.seconds);
  return image;
}
#endif

#if SHADEPROOF_HAVE_POVRAY
model::Image render_povray(const model::Scene& scene, const RenderArgs& args,
                           std::ostream& log_out) {
  povray::Options options;
  options.executable = args.povray;
  options.timeout_seconds = args.timeout;
  povray::Log log;
  model::Image image = povray::render(scene, options, &log);
  log_out << "povray: " << log.version << ", " << log.output_format << ", " << log.seconds
          << " s\n";
  for (const auto& term : log.terms) {
    if (term.fidelity == povray::Fidelity::approximate)
      log_out << "  approximate: " << term.term << " (" << term.why << ")\n";
  }
  image.metadata["shadeproof:backend"] = "povray";
  image.metadata["shadeproof:visibility"] = "raycast";
  image.metadata["shadeproof:seconds"] = std::to_string(log.seconds);
  return image;
}
#endif

#if SHADEPROOF_HAVE_MESA
model::Image render_mesa(const model::Scene& scene, const RenderArgs& args,
                         std::ostream& log_out) {
  mesa::Options options;
  options.driver = args.gl_driver == "softpipe" ? mesa::Driver::softpipe : mesa::Driver::llvmpipe;
  options.threads = args.threads;
  options.timeout_seconds = args.timeout;
  options.fragment_shader = args.fragment_shader;
  options.vertex_shader = args.vertex_shader;
  mesa::Log log;
  model::Image image = mesa::render(scene, options, &log);
  log_out << "mesa: " << log.renderer << ", OpenGL " << log.version << ", GLSL "
          << log.glsl_version << "; programs " << image.metadata["shadeproof:mesa_programs"]
          << "; set-up " << log.setup_seconds << " s, frame " << log.seconds << " s\n";
  for (const auto& term : log.terms) {
    if (term.fidelity == model::Fidelity::approximate)
      log_out << "  approximate: " << term.term << " (" << term.why << ")\n";
  }
  if (!log.messages.empty()) log_out << "  compiler: " << log.messages;
  image.metadata["shadeproof:backend"] = "mesa";
  image.metadata["shadeproof:visibility"] = "raster";
  image.metadata["shadeproof:precision"] = "24";
  if (!args.fragment_shader.empty())
    image.metadata["shadeproof:fragment_shader"] = args.fragment_shader;
  if (!args.vertex_shader.empty()) image.metadata["shadeproof:vertex_shader"] = args.vertex_shader;
  return image;
}
#endif

int run_render(const RenderArgs& args, CLI::App& command) {
  const bool reference_only = command.count("--precision") + command.count("--visibility") +
                                  command.count("--inputs") + command.count("--certify") +
                                  command.count("--certify-samples") >
                              0;
  const bool fast_only = command.count("--mode") + command.count("--target") > 0;
  const bool povray_only = command.count("--povray") > 0;
  const bool mesa_only = command.count("--gl-driver") + command.count("--fragment-shader") +
                             command.count("--vertex-shader") > 0;
  const bool external = args.backend == "povray" || args.backend == "mesa";
  if (args.backend != "reference" && reference_only) {
    std::cerr << "error: --precision, --visibility, --inputs and --certify belong to the "
                 "reference backend\n";
    return model::kExitBadInput;
  }
  if (args.backend != "fast" && fast_only) {
    std::cerr << "error: --mode and --target belong to the fast backend\n";
    return model::kExitBadInput;
  }
  if (args.backend != "povray" && povray_only) {
    std::cerr << "error: --povray belongs to the povray backend\n";
    return model::kExitBadInput;
  }
  if (args.backend != "mesa" && mesa_only) {
    std::cerr << "error: --gl-driver, --fragment-shader and --vertex-shader belong to the mesa "
                 "backend\n";
    return model::kExitBadInput;
  }
  if (!external && command.count("--timeout") > 0) {
    std::cerr << "error: --timeout belongs to the povray and mesa backends\n";
    return model::kExitBadInput;
  }

  check_output_file("-o", args.output,
                    {args.scene_path, args.fragment_shader, args.vertex_shader}, ".exr");

  model::LoadOptions load_options;
  load_options.max_pixels = args.max_pixels;
  load_options.confine_dir = args.confine;
  model::LoadStats stats;
  const model::Scene scene = model::load_scene(args.scene_path, load_options, &stats);
  check_output_file("-o", args.output, stats.files, ".exr");  // and its OBJ files
  if (stats.zero_area_triangles > 0 && !args.quiet) {
    std::cerr << "load: " << stats.zero_area_triangles
              << " zero-area triangles skipped in the scene's meshes\n";
  }

  std::ostringstream discarded;  // -q: the log goes nowhere, errors still to stderr
  std::ostream& log_out = args.quiet ? static_cast<std::ostream&>(discarded) : std::cerr;
  int exit_code = model::kExitOk;
  model::Image image;
  if (args.backend == "reference") {
#if SHADEPROOF_HAVE_REFERENCE
    image = render_reference(scene, args, log_out, exit_code);
#else
    std::cerr << "error: this build has no reference backend\n";
    return model::kExitUnavailable;
#endif
  } else if (args.backend == "fast") {
#if SHADEPROOF_HAVE_FAST
    image = render_fast(scene, args, log_out);
#else
    std::cerr << "error: this build has no fast backend\n";
    return model::kExitUnavailable;
#endif
  } else if (args.backend == "mesa") {
#if SHADEPROOF_HAVE_MESA
    image = render_mesa(scene, args, log_out);
#else
    std::cerr << "error: this build has no mesa backend (OSMesa was not found at build time)\n";
    return model::kExitUnavailable;
#endif
  } else {
#if SHADEPROOF_HAVE_POVRAY
    image = render_povray(scene, args, log_out);
#else
    std::cerr << "error: this build has no povray backend\n";
    return model::kExitUnavailable;
#endif
  }
  if (exit_code != model::kExitOk) return exit_code;  // nothing written
  // The net under every backend: the loader refuses numbers outside the documented ranges,
  // so a NaN or -inf colour left is the backend's defect (exit 70, nothing written).
  if (const std::string problem = model::undefined_colour_problem(image); !problem.empty())
    throw std::logic_error(args.backend + " rendered " + scene.name + ": " + problem +
                           " (a defect of the backend; nothing written)");

  image.metadata["shadeproof:scene"] = args.scene_path;
  image.metadata["shadeproof:scene_name"] = scene.name;
  model::write_exr(args.output, image);
  if (!args.quiet) log_out << "wrote " << args.output << '\n';
  return model::kExitOk;
}

Runner setup(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand(
      "render",
      "Render one scene with one backend into a float32 OpenEXR (R, G, B linear and "
      "unclamped; A coverage; Z depth; id primitive id + 1). Limits: 16384 pixels a side, "
      "--max-pixels in all, 16777216 triangles per scene (docs/robustness.md). A NaN colour "
      "in the result is a defect of the backend: exit 70, nothing written.");
  command->add_option("scene", args->scene_path, "Scene file (JSON, docs/scene-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output, "Output EXR file")->required();
  command
      ->add_option("--backend", args->backend,
                   "reference: the high-precision oracle; fast: the SIMD rasterizer; "
                   "povray: POV-Ray 3.7 (an independent ray tracer); mesa: OpenGL through "
                   "Mesa (fixed function and GLSL, docs/mesa.md)")
      ->check(CLI::IsMember({"reference", "fast", "povray", "mesa"}))
      ->capture_default_str();
  command
      ->add_option("--precision", args->precision,
                   "reference: significand bits (24 float, 53 double, 64 long double, "
                   "113 float128, any other number ≥ 16: MPFR)")
      ->check(whole_in(16, 100000))
      ->capture_default_str();
  command
      ->add_option("--visibility", args->visibility,
                   "reference: raster (fixed-point rasterization), raycast (exact ray "
                   "intersection), auto (raycast when the scene needs ray tracing)")
      ->check(CLI::IsMember({"auto", "raster", "raycast"}))
      ->capture_default_str();
  command
      ->add_option("--inputs", args->inputs,
                   "reference: exact, or float32 (round every scene number to float32 "
                   "first: the error any float32 renderer pays for its inputs)")
      ->check(CLI::IsMember({"exact", "float32"}))
      ->capture_default_str();
  command->add_flag("--certify", args->certify,
                    "reference: re-evaluate a pixel sample at twice the precision; fail "
                    "(exit 1, nothing written) if any float32 value would differ");
  command->add_option("--certify-samples", args->certify_samples, "Pixels --certify checks")
      ->check(whole_in(1, 1 << 30))
      ->capture_default_str();
  command
      ->add_option("--mode", args->mode,
                   "fast: accurate (stable formulations) or fast (approximations)")
      ->check(CLI::IsMember({"accurate", "fast"}))
      ->capture_default_str();
  command
      ->add_option("--target", args->target,
                   "fast: SIMD target (auto = best this CPU supports)")
      ->check(CLI::IsMember({"auto", "avx3", "avx2", "sse4", "ssse3", "scalar"}))
      ->capture_default_str();
  command->add_option("--povray", args->povray, "povray: the POV-Ray executable")
      ->capture_default_str();
  command
      ->add_option("--gl-driver", args->gl_driver,
                   "mesa: the Gallium driver, llvmpipe (LLVM JIT) or softpipe (interpreter)")
      ->check(CLI::IsMember({"llvmpipe", "softpipe"}))
      ->capture_default_str();
  command
      ->add_option("--fragment-shader", args->fragment_shader,
                   "mesa: your own GLSL fragment shader, drawn on every object under the "
                   "documented interface (docs/mesa.md, \"Your own shader\")")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--vertex-shader", args->vertex_shader,
                   "mesa: your own GLSL vertex shader (with --fragment-shader)")
      ->check(CLI::ExistingFile);
  command->add_option("--timeout", args->timeout, "povray, mesa: seconds before it is killed")
      ->check(seconds())
      ->capture_default_str();
  command->add_option("--threads", args->threads,
                      "Worker threads, 0 = all cores (mesa: llvmpipe's LP_NUM_THREADS)")
      ->check(whole_in(0, 1024))
      ->capture_default_str();
  command
      ->add_option("--max-pixels", args->max_pixels,
                   "Refuse scenes with more pixels than this (width × height; a side is at "
                   "most 16384)")
      ->check(whole_in(1, static_cast<double>(model::kMaxPixelsLimit)))
      ->capture_default_str();
  command
      ->add_option("--confine", args->confine,
                   "Refuse OBJ paths that lead outside this folder (symbolic links resolved)")
      ->check(CLI::ExistingDirectory);
  command->add_flag("-q,--quiet", args->quiet, "Print only errors");
  return [args, command] { return run_render(*args, *command); };
}

const bool registered = register_command("render", 10, setup);

}  // namespace
}  // namespace shadeproof::cli
