// The configurations a suite is rendered with: the truth (the reference at the truth
// precision), the reference at lower precisions and with float32 inputs, the fast path in
// its two modes, and users' own renderers (cmd backends).
#pragma once

#include <string>
#include <vector>

namespace shadeproof::harness {

enum class BackendKind { reference, fast, command, povray, mesa };

struct Configuration {
  std::string name;  // "truth", "reference-53", "reference-f32in", "fast-accurate", "cmd", …
  BackendKind backend = BackendKind::reference;
  std::string label;             // for people: "reference, double (53 bits)"
  int precision_bits = 0;        // reference: significand bits
  bool inputs_float32 = false;   // reference: every scene number rounded to float32 first
  bool raycast = false;          // reference: raycast visibility (what POV-Ray is compared to)
  bool fast_mode = false;        // fast: Mode::fast instead of Mode::accurate
  std::string command;           // command: the template, "PROGRAM ARGS {scene} {out}"
  std::string gl_driver;         // mesa: "llvmpipe" or "softpipe"
  std::string fragment_shader;   // mesa: a user's shaders (glsl-NAME configurations)
  std::string vertex_shader;
};

// "reference-f32in" renders at this precision: double's own error (~1e-16 relative) is eight
// orders of magnitude below the float32 input rounding it measures, and it costs far less
// than float128.
inline constexpr int kFloat32InputsPrecision = 53;

// A configuration name a gate file may use: "truth", "reference-<bits>" (16 ≤ bits),
// "reference-f32in", "reference-raycast", "fast-accurate", "fast-fast", "povray",
// "mesa-llvmpipe", "mesa-softpipe", "cmd", "cmd-<name>", "glsl-<name>".
bool is_configuration_name(const std::string& name);

// The configurations of one run, truth first. `backends` holds tokens of --backends:
// "reference" (the truth, the lower precisions 24/53/64/113 below the truth, and
// reference-f32in), "fast" (fast-accurate, fast-fast), "povray" (POV-Ray and
// reference-raycast, the truth in raycast visibility it is compared with), "mesa"
// (mesa-llvmpipe, mesa-softpipe), or single configuration names.
// `commands` holds --backend values "cmd:TEMPLATE" or "NAME=cmd:TEMPLATE" (a user's renderer)
// and "NAME=mesa-glsl:FRAG[,VERT]" (a user's shaders drawn by Mesa llvmpipe: configuration
// glsl-NAME). The truth is always included. Throws model::InputError ("--backends", token, problem) for unknown
// tokens, a duplicate name, or a malformed command.
std::vector<Configuration> make_configurations(const std::vector<std::string>& backends,
                                               int truth_bits,
                                               const std::vector<std::string>& commands);

// "reference-113" is the truth itself when the truth is 113 bits: the name it runs under.
std::string canonical_name(const std::string& name, int truth_bits);

}  // namespace shadeproof::harness
