// What a run found: the data every report is written from (summary.json is this, verbatim;
// docs/harness.md gives its schema). Paths are relative to the output directory.
#pragma once

#include "shadeproof/harness/gate.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shadeproof::harness {

// Wall-clock seconds of --repeat renders.
struct Timing {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  int repeats = 0;
};

// The metrics of one image pair as the comparison library reports them, by name
// ("max_abs", "mean_abs", "rmse", "psnr", "max_ulp", "mean_ulp", "coverage_only_a", …).
// Non-finite values (psnr of identical images) are kept; summary.json writes them as strings.
using Metrics = std::map<std::string, double>;

enum class RenderStatus { rendered, skipped, failed };

// One scene rendered with one configuration.
struct RenderRecord {
  std::string configuration;
  RenderStatus status = RenderStatus::skipped;
  std::string reason;           // skipped / failed: why (a NotExpressible message, stderr, …)
  Timing timing;
  std::string preview;          // PNG, clamped and sRGB-encoded
  std::string image;            // EXR when kept (--keep-images), else empty
  std::optional<Metrics> error; // against `error_against` (absent for a truth itself)
  // The truth `error` is measured against: "truth", or for POV-Ray (a ray tracer: its
  // silhouettes are those of the ray cast) "reference-raycast", the reference in raycast
  // visibility at the truth's precision; empty for the truth and for reference-raycast, which
  // are truths themselves.
  std::string error_against = "truth";
};

enum class Verdict { pass, warn, fail, skipped };

// One gated pair of one scene.
struct PairRecord {
  std::string a, b;
  Verdict verdict = Verdict::skipped;
  std::string reason;                 // skipped: why
  Thresholds thresholds;
  std::string why;                    // from the gate file
  Metrics metrics;
  std::vector<std::string> failures;  // each with the numbers: "max_abs 3.1e-3 > fail 1e-6"
  std::vector<std::string> warnings;
  std::string heatmap;                // PNG of log10 |a − b| (assets/heatmap_scale.png)
  std::string coverage_mask;          // PNG of coverage and primitive id differences
};

struct SceneRecord {
  std::string name;
  std::string file;  // the scene file as given
  int width = 0, height = 0;
  std::string error;  // the scene could not be loaded: the message (the scene fails)
  std::string plot;   // its error-versus-time PNG, empty when not made
  std::vector<RenderRecord> renders;
  std::vector<PairRecord> pairs;
  Verdict verdict = Verdict::skipped;  // worst pair verdict; skipped when nothing was compared
};

struct ConfigurationInfo {
  std::string name;
  std::string label;
};

struct Totals {
  int scenes = 0;
  int pairs = 0, passed = 0, warned = 0, failed = 0, skipped = 0;
};

struct Summary {
  int schema = 1;
  std::string suite;   // the suite directory as given
  std::string gate;    // the gate file as given
  int truth_bits = 113;
  std::string shard;   // "I/N", empty when whole
  std::vector<std::string> merged_from;  // report --merge: the shard directories
  std::vector<ConfigurationInfo> configurations;
  std::vector<SceneRecord> scenes;  // in name order
  Totals totals;
  std::string plot;          // the error-versus-time PNG, empty when not made
  std::string plot_message;  // why there is no plot (matplotlib missing, …)
  int exit_code = 0;
};

const char* verdict_name(Verdict verdict);
const char* status_name(RenderStatus status);
Verdict worse(Verdict a, Verdict b);  // fail > warn > pass > skipped

// The scene's renders that failed (a crash, a bad exit code, no image) and that no failed
// gated pair names (a pair naming one fails with it): each fails its scene, so that a
// renderer that does not run is never part of a passed gate.
std::vector<const RenderRecord*> unpaired_failures(const SceneRecord& scene);

// Recomputes every scene verdict, the totals and the exit code (1 when any pair or scene
// failed) from the pair verdicts, the load errors and the unpaired failed renders.
void tally(Summary& summary);

}  // namespace shadeproof::harness
