// The gate file of a suite: per scene, which pairs of configurations are compared and the
// thresholds each must meet, every number with the reasoning behind it (docs/harness.md).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shadeproof::harness {

// Thresholds of one pair, named and defaulted as `shadeproof compare` takes them (which
// follows OpenImageIO's idiff: fail 1e-6, failpercent 0; shadeproof/compare/thresholds.hpp
// has the exact rule). Every colour threshold is a tolerance: a pixel fails only when it is
// outside all of them. They apply to the pixels both images cover with the same primitive;
// coverage is gated apart (allow-coverage) and never hidden by them.
struct Thresholds {
  double fail = 1e-6;                       // |a − b| of a channel
  double failrelative = 0.0;                // idiff's relative error |a − b| / ((|a|+|b|)/2)
  double failpercent = 0.0;                 // percent of compared pixels allowed to fail
  std::optional<double> hardfail;           // any pixel over this fails the pair outright
  std::optional<std::uint64_t> fail_ulp;    // float32 ULP distance (unset: no condition)
  std::optional<double> warn;               // unset: the same as fail (no separate warning)
  double warnrelative = 0.0;
  double warnpercent = 0.0;
  std::optional<double> hardwarn;
  std::optional<std::uint64_t> warn_ulp;
  std::uint64_t allow_failures = 0;         // failing pixels allowed before the pair fails
  std::uint64_t allow_coverage = 0;         // pixels allowed to differ in coverage or id
  // A floor-ratio pair (floor non-empty) is judged by the ratio alone, per pixel and channel
  //   r = |a − b| / (floor_factor·|floor − b| + floor_ulp·ulp₃₂(b)),
  // b the truth, `floor` a configuration whose error measures what a's inputs alone cost; a
  // pixel fails when some channel has r > max_ratio (floor_ratio.hpp). The colour
  // thresholds above do not apply to it; allow-failures and allow-coverage do.
  std::string floor;                        // configuration name; empty: not a ratio pair
  double floor_factor = 2.0;                // k
  double floor_ulp = 4.0;                   // u, in float32 ulps of the truth value
  std::optional<double> max_ratio;          // R (required with floor)
  // A steps pair (fail_steps set) is judged in a's own output steps (model::Image::step:
  // POV-Ray's 16-bit step of the exposure each value came from), one threshold per value: a
  // channel fails when |a − b| > fail_steps·step(a). fail, failrelative, fail-ulp and the
  // warn ones do not apply to it; a must deliver steps (else the pair fails, saying so).
  std::optional<double> fail_steps;
  std::optional<double> warn_steps;         // unset: the same as fail_steps
};

// One comparison: configuration `a` against configuration `b` (the truth unless stated).
struct PairGate {
  std::string a;
  std::string b = "truth";
  Thresholds thresholds;
  std::string why;      // the reasoning for these numbers (required, non-empty)
  std::string pointer;  // where in the gate file it is written, e.g. "/scenes/cube/pairs/1"
};

struct SceneGate {
  std::string why;
  // The pairs gating the scene: its "pairs" (replacing the default pairs), or with "amend"
  // the default pairs with those it lists (same a and b) replaced.
  std::vector<PairGate> pairs;
};

struct Gate {
  std::string path;
  std::string why;
  SceneGate defaults;
  std::map<std::string, SceneGate> scenes;

  // The pairs gating `scene`: its own entry if it has one, else the default.
  const std::vector<PairGate>& pairs_for(const std::string& scene) const;
};

// Parses and strictly validates a gate file: unknown keys, scene names not in
// `scene_names`, unknown configuration names (configuration.hpp), a pair of a configuration
// with itself, missing "why" and out-of-range numbers are refused with model::InputError
// naming the file, the JSON pointer and the problem.
Gate parse_gate(const std::string& text, const std::string& path,
                const std::vector<std::string>& scene_names);
Gate load_gate(const std::string& path, const std::vector<std::string>& scene_names);

}  // namespace shadeproof::harness
