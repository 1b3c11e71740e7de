// POV-Ray 3.7 as an independent reference: the scene exported to SDL, each term classified
// (exact, approximate, not expressible), povray run headless in a fresh temporary directory
// with a time limit, its image read back as linear floats. docs/povray.md says what maps how
// and which facts about POV-Ray were verified by which test render.
#pragma once

#include "shadeproof/model/fidelity.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <string>
#include <vector>

namespace shadeproof::povray {

struct Options {
  std::string executable = "povray";  // looked up on PATH unless it contains a '/'
  double timeout_seconds = 120;       // the process group is killed after this
  bool keep_files = false;            // keep the temporary directory (its path goes to the log)
  // render() first runs `povray --version` (~0.7 s); a caller that has checked available()
  // once (the suite runner) turns it off.
  bool check_version = true;
};

using model::Fidelity;
using model::TermClass;
using model::to_string;

// Every term the scene uses, in scene order (camera, lights, materials in use, objects,
// environment). Deterministic.
std::vector<TermClass> classify(const model::Scene& scene);

// The SDL text of the scene. Deterministic; only numbers formatted here reach it (no text of
// the scene: names are left out), so no directive can come from the scene. Terms that are
// not expressible are written as closely as POV-Ray allows; render() refuses them.
std::string export_sdl(const model::Scene& scene);

struct Log {
  std::string version;            // "POV-Ray 3.7.0.10.unofficial"
  std::vector<TermClass> terms;   // classify(scene)
  std::string command;            // the argument vector, space-separated
  std::string output_format;      // "png16", "exr-half" or "png16-exposures (N exposures…)"
  double seconds = 0;             // wall-clock time of the povray process
  std::string stderr_text;        // everything povray wrote to stderr
  std::string directory;          // the temporary directory (removed unless keep_files)
};

// Runs `<executable> --version` (POV-Ray 3.7 prints its banner to stderr and exits 0) and
// checks that it is POV-Ray 3.7. On false, *why says what is wrong.
bool available(const Options& options, std::string* why);

// The scene at exposure 2^-k: every quantity of light (each light's ambient, diffuse and
// specular colour, the global ambient, every emission, the environment's and the background's
// colours) times 2^-k, exactly (a power of two; k < 0 brightens); materials, geometry and
// attenuation as they
// are. POV-Ray's image is linear in them (docs/povray.md, "Exposures").
model::Scene at_exposure(const model::Scene& scene, int k);

// Renders the scene with POV-Ray at exposures 2^0, 2^-1, …, each a 16-bit PNG, until no
// covered value clips at 1; each value is taken from the first exposure 2^-k where it is below
// 1 and multiplied by 2^k, and image.step holds its step 2^k/65535 (values beyond 2^30: from
// the half-float EXR at 2^-30, the step the half's ulp). Coverage from POV-Ray's alpha (the background is
// transmit 1): A > 0 → 1; uncovered pixels take the scene's background colour (POV-Ray
// writes 0 there), rounded as the 16-bit output rounds. Metadata "shadeproof:coverage" is
// "alpha", or "unknown" when some alpha lay strictly between 0 and 1 (a camera ray saw the
// background through glass; "shadeproof:povray_partial_alpha" counts them). POV-Ray gives
// no id or depth: id 0, depth +inf.
// Throws model::NotExpressible naming the first term that is not expressible and why,
// model::BackendUnavailable when povray cannot be started, model::IoError with POV-Ray's
// message (its stderr) when it fails or is killed at the time limit.
model::Image render(const model::Scene& scene, const Options& options, Log* log = nullptr);

}  // namespace shadeproof::povray
