// The backends as the harness calls them.
#include "shadeproof/harness/backends.hpp"

#include "shadeproof/harness/command_backend.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/interrupt.hpp"

#if SHADEPROOF_HARNESS_HAVE_REFERENCE
#include "shadeproof/render/reference_renderer.hpp"
#endif
#if SHADEPROOF_HARNESS_HAVE_FAST
#include "shadeproof/fast/fast_renderer.hpp"
#endif
#if SHADEPROOF_HARNESS_HAVE_POVRAY
#include "shadeproof/povray/povray_backend.hpp"
#endif
#if SHADEPROOF_HARNESS_HAVE_MESA
#include "shadeproof/mesa/mesa_backend.hpp"
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <stdexcept>

namespace shadeproof::harness {
namespace {

// Kept short in a report: a whole log is in the backend's own output.
std::string first_lines(const std::string& text, std::size_t max_chars = 600) {
  return text.size() <= max_chars ? text : text.substr(0, max_chars) + "…";
}

model::Image render_command(const Configuration& c, const RenderRequest& request,
                            double& seconds) {
  const auto argv = substitute(split_command(c.command), request.scene_path, request.output_path);
  std::remove(request.output_path.c_str());
  const model::TemporaryPath partial(request.output_path);  // an interrupt leaves no half image
  const CommandResult run = run_command(argv, request.time_limit_seconds);
  seconds = run.seconds;
  if (!run.started) throw std::runtime_error(run.error);
  if (run.timed_out) {
    throw std::runtime_error("no result within the time limit of " +
                             std::to_string(request.time_limit_seconds) + " s (killed)");
  }
  if (run.exit_code == model::kExitNotExpressible) {
    throw model::NotExpressible(run.stderr_text.empty() ? "exit code 4 (no reason given)"
                                                        : first_lines(run.stderr_text));
  }
  if (run.exit_code != 0) {
    std::string what = run.signal ? "killed by signal " + std::to_string(run.signal)
                                  : "exit code " + std::to_string(run.exit_code);
    if (!run.stderr_text.empty()) what += ": " + first_lines(run.stderr_text);
    throw std::runtime_error(what);
  }
  return model::read_exr(request.output_path);
}

// One run; returns its wall-clock seconds. Throws what the backend throws.
model::Image render_once(const Configuration& c, const RenderRequest& request, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  [[maybe_unused]] auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  switch (c.backend) {
    case BackendKind::reference: {
#if SHADEPROOF_HARNESS_HAVE_REFERENCE
      reference::RenderOptions options;
      options.precision_bits = c.precision_bits;
      options.inputs_float32 = c.inputs_float32;
      if (c.raycast) options.visibility = reference::VisibilityRequest::raycast;
      options.threads = request.threads;
      model::Image image = reference::render(*request.scene, options);
      seconds = elapsed();
      return image;
#else
      break;
#endif
    }
    case BackendKind::fast: {
#if SHADEPROOF_HARNESS_HAVE_FAST
      fast::Options options;
      options.mode = c.fast_mode ? fast::Mode::fast : fast::Mode::accurate;
      options.threads = request.threads;
      model::Image image = fast::render(*request.scene, options);
      seconds = elapsed();
      return image;
#else
      break;
#endif
    }
    case BackendKind::povray: {
#if SHADEPROOF_HARNESS_HAVE_POVRAY
      // render() classifies first and refuses a term it cannot express before any process
      // starts; the runner has checked the executable once (povray_available).
      povray::Options options;
      options.executable = request.povray_executable;
      options.timeout_seconds = request.time_limit_seconds;
      options.check_version = false;
      model::Image image = povray::render(*request.scene, options);
      seconds = elapsed();
      return image;
#else
      break;
#endif
    }
    case BackendKind::mesa: {
#if SHADEPROOF_HARNESS_HAVE_MESA
      // The frame's own time (upload, draw, glFinish, read back), as for the in-process
      // backends: the child process, the context and shader compilation are set-up.
      mesa::Options options;
      options.driver = c.gl_driver == "softpipe" ? mesa::Driver::softpipe : mesa::Driver::llvmpipe;
      options.threads = request.threads;
      options.timeout_seconds = request.time_limit_seconds;
      options.fragment_shader = c.fragment_shader;
      options.vertex_shader = c.vertex_shader;
      mesa::Log log;
      model::Image image = mesa::render(*request.scene, options, &log);
      seconds = log.seconds;
      return image;
#else
      break;
#endif
    }
    case BackendKind::command:
      return render_command(c, request, seconds);
  }
  throw model::BackendUnavailable(std::string("this build has no ") + backend_name(c.backend) +
                                  " backend");
}

}  // namespace

bool backend_in_build(BackendKind backend) {
  switch (backend) {
    case BackendKind::reference:
#if SHADEPROOF_HARNESS_HAVE_REFERENCE
      return true;
#else
      return false;
#endif
    case BackendKind::fast:
#if SHADEPROOF_HARNESS_HAVE_FAST
      return true;
#else
      return false;
#endif
    case BackendKind::povray:
#if SHADEPROOF_HARNESS_HAVE_POVRAY
      return true;
#else
      return false;
#endif
    case BackendKind::mesa:
#if SHADEPROOF_HARNESS_HAVE_MESA
      return true;
#else
      return false;
#endif
    case BackendKind::command:
      return true;
  }
  return false;
}

bool mesa_available([[maybe_unused]] const std::string& driver, std::string* why) {
#if SHADEPROOF_HARNESS_HAVE_MESA
  return mesa::available(driver == "softpipe" ? mesa::Driver::softpipe : mesa::Driver::llvmpipe,
                         why);
#else
  if (why) *why = "this build has no mesa backend (OSMesa was not found at build time)";
  return false;
#endif
}

bool povray_available([[maybe_unused]] const std::string& executable, std::string* why) {
#if SHADEPROOF_HARNESS_HAVE_POVRAY
  povray::Options options;
  options.executable = executable;
  return povray::available(options, why);
#else
  if (why) *why = "this build has no povray backend";
  return false;
#endif
}

bool backend_in_build(const std::string& name) {
  if (name == "reference") return backend_in_build(BackendKind::reference);
  if (name == "fast") return backend_in_build(BackendKind::fast);
  if (name == "cmd") return true;
  if (name == "povray") return backend_in_build(BackendKind::povray);
  if (name == "mesa") return backend_in_build(BackendKind::mesa);
  return false;
}

const char* backend_name(BackendKind backend) {
  switch (backend) {
    case BackendKind::reference: return "reference";
    case BackendKind::fast: return "fast";
    case BackendKind::command: return "cmd";
    case BackendKind::povray: return "povray";
    case BackendKind::mesa: return "mesa";
  }
  return "?";
}

Timing timing_of(std::vector<double> seconds) {
  Timing t;
  if (seconds.empty()) return t;
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  t.min = seconds.front();
  t.max = seconds.back();
  t.median = n % 2 == 1 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
  t.repeats = static_cast<int>(n);
  return t;
}

RenderOutcome render_configuration(const Configuration& configuration,
                                   const RenderRequest& request) {
  RenderOutcome out;
  std::vector<double> samples;
  try {
    for (int run = 0; run < std::max(1, request.repeat); ++run) {
      double seconds = 0.0;
      model::Image image = render_once(configuration, request, seconds);
      // As `shadeproof render`: a NaN or -inf colour is a failed render, never compared.
      if (const std::string problem = model::undefined_colour_problem(image); !problem.empty())
        throw std::runtime_error(problem + " (a defect of the backend)");
      samples.push_back(seconds);
      if (run == 0) out.image = std::move(image);
    }
    out.status = RenderStatus::rendered;
    out.timing = timing_of(samples);
  } catch (const model::NotExpressible& e) {
    out.status = RenderStatus::skipped;
    out.reason = std::string("not expressible: ") + e.what();
  } catch (const model::BackendUnavailable& e) {
    out.status = RenderStatus::skipped;
    out.reason = std::string("unavailable: ") + e.what();
  } catch (const std::exception& e) {
    out.status = RenderStatus::failed;
    out.reason = e.what();
  }
  return out;
}

}  // namespace shadeproof::harness
