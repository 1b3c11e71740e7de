// Rendering one scene with one configuration, in-process through the backends' library APIs
// (the cmd backend excepted: it runs the user's program), timed over --repeat runs.
#pragma once

#include "shadeproof/harness/configuration.hpp"
#include "shadeproof/harness/results.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <string>

namespace shadeproof::harness {

// Whether this build contains the backend ("reference", "fast", "povray", "mesa"; "cmd"
// always).
bool backend_in_build(BackendKind backend);
bool backend_in_build(const std::string& name);  // "reference", "fast", "cmd", "povray", "mesa"
const char* backend_name(BackendKind backend);

struct RenderRequest {
  const model::Scene* scene = nullptr;
  std::string scene_path;   // {scene} of the cmd backend
  std::string output_path;  // {out} of the cmd backend (an EXR it writes)
  int repeat = 1;
  int threads = 0;
  double time_limit_seconds = 600.0;  // cmd, povray and mesa backends: per run
  std::string povray_executable = "povray";  // checked once by the runner (povray_available)
};

struct RenderOutcome {
  RenderStatus status = RenderStatus::skipped;
  std::string reason;
  Timing timing;
  model::Image image;  // the first run's (every backend is deterministic)
};

// Never throws for a renderable scene: not expressible → skipped with the backend's
// reason; the backend missing from this build → skipped; anything else going wrong (a cmd
// program failing, timing out, writing no EXR) → failed with the reason.
RenderOutcome render_configuration(const Configuration& configuration,
                                   const RenderRequest& request);

// Whether the POV-Ray executable runs and is POV-Ray 3.7 (false in a build without the povray
// backend); *why: its version line, or what is wrong.
bool povray_available(const std::string& executable, std::string* why);

// Whether Mesa makes a context with this Gallium driver ("llvmpipe", "softpipe"); false in a
// build without the mesa backend. *why: GL_RENDERER and GL_VERSION, or what is wrong.
bool mesa_available(const std::string& driver, std::string* why);

// Median, min and max of the samples (the median of an even count is the mean of the two
// middle ones).
Timing timing_of(std::vector<double> seconds);

}  // namespace shadeproof::harness
