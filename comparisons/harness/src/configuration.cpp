// The configurations of a run and their names.
#include "shadeproof/harness/configuration.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <algorithm>
#include <charconv>
#include <optional>

namespace shadeproof::harness {
namespace {

constexpr int kMinBits = 16;
constexpr int kMaxBits = 100000;

// "reference-53" → 53; anything else → nullopt.
std::optional<int> reference_bits(const std::string& name) {
  constexpr std::string_view prefix = "reference-";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  int bits = 0;
  const auto [end, error] = std::from_chars(first, last, bits);
  if (error != std::errc() || end != last || first == last) return std::nullopt;
  if (bits < kMinBits || bits > kMaxBits) return std::nullopt;
  return bits;
}

bool is_command_name(const std::string& name) {
  if (name == "cmd") return true;
  // Bounded: the name becomes file names (NAME.exr, A--B.heat.png) in the scene's folder.
  if (name.rfind("cmd-", 0) != 0 || name.size() == 4 || name.size() > model::kMaxNameBytes)
    return false;
  return std::all_of(name.begin() + 4, name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::string scalar_label(int bits) {
  switch (bits) {
    case 24: return "float (24 bits)";
    case 53: return "double (53 bits)";
    case 64: return "long double (64 bits)";
    case 113: return "float128 (113 bits)";
    default: return "MPFR (" + std::to_string(bits) + " bits)";
  }
}

Configuration reference_at(int bits, bool truth) {
  Configuration c;
  c.name = truth ? "truth" : "reference-" + std::to_string(bits);
  c.backend = BackendKind::reference;
  c.precision_bits = bits;
  c.label = std::string(truth ? "truth: " : "") + "reference, " + scalar_label(bits);
  return c;
}

Configuration float32_inputs() {
  Configuration c = reference_at(kFloat32InputsPrecision, false);
  c.name = "reference-f32in";
  c.inputs_float32 = true;
  c.label = "reference, float32 inputs, " + scalar_label(kFloat32InputsPrecision);
  return c;
}

Configuration fast_in(bool fast_mode) {
  Configuration c;
  c.name = fast_mode ? "fast-fast" : "fast-accurate";
  c.backend = BackendKind::fast;
  c.fast_mode = fast_mode;
  c.precision_bits = 24;
  c.label = fast_mode ? "fast path, fast mode" : "fast path, accurate mode";
  return c;
}

// POV-Ray traces rays, so it is compared with the reference in raycast visibility at the
// truth precision (docs/povray.md).
Configuration povray_backend() {
  Configuration c;
  c.name = "povray";
  c.backend = BackendKind::povray;
  c.precision_bits = 24;  // float colours, 16-bit PNG output
  c.label = "POV-Ray 3.7";
  return c;
}

Configuration reference_raycast(int truth_bits) {
  Configuration c = reference_at(truth_bits, false);
  c.name = "reference-raycast";
  c.raycast = true;
  c.label = "reference, raycast visibility, " + scalar_label(truth_bits);
  return c;
}

Configuration command_backend(const std::string& value) {
  Configuration c;
  c.backend = BackendKind::command;
  std::string spec = value;
  c.name = "cmd";
  const auto equals = value.find('=');
  const auto colon = value.find("cmd:");
  if (equals != std::string::npos && colon != std::string::npos && equals < colon) {
    c.name = "cmd-" + value.substr(0, equals);
    spec = value.substr(equals + 1);
  }
  if (spec.rfind("cmd:", 0) != 0 || !is_command_name(c.name)) {
    throw model::InputError("--backend", value,
                            "expected 'cmd:PROGRAM ARGS {scene} {out}' or "
                            "'NAME=cmd:…' (NAME of a-z, 0-9, _ and -, at most " +
                                std::to_string(model::kMaxNameBytes - 4) + " of them)");
  }
  c.command = spec.substr(4);
  if (c.command.find("{scene}") == std::string::npos ||
      c.command.find("{out}") == std::string::npos) {
    throw model::InputError("--backend", value, "the command must contain {scene} and {out}");
  }
  c.label = "command: " + c.command;
  return c;
}

}  // namespace

bool is_configuration_name(const std::string& name) {
  return name == "truth" || name == "reference-f32in" || name == "reference-raycast" ||
         name == "povray" || name == "fast-accurate" ||
         name == "fast-fast" || reference_bits(name).has_value() || is_command_name(name);
}

std::string canonical_name(const std::string& name, int truth_bits) {
  const auto bits = reference_bits(name);
  return bits && *bits == truth_bits ? "truth" : name;
}

std::vector<Configuration> make_configurations(const std::vector<std::string>& backends,
                                               int truth_bits,
                                               const std::vector<std::string>& commands) {
  std::vector<Configuration> out{reference_at(truth_bits, true)};
  auto add = [&](Configuration c, const std::string& token) {
    c.name = canonical_name(c.name, truth_bits);
    const bool present = std::any_of(out.begin(), out.end(),
                                     [&](const Configuration& o) { return o.name == c.name; });
    if (present && c.backend == BackendKind::command) {
      throw model::InputError("--backend", token, "a second backend named " + c.name);
    }
    if (!present) out.push_back(std::move(c));
  };
  for (const std::string& token : backends) {
    if (token == "reference") {
      for (int bits : {24, 53, 64, 113}) {
        if (bits < truth_bits) add(reference_at(bits, false), token);
      }
      add(float32_inputs(), token);
    } else if (token == "fast") {
      add(fast_in(false), token);
      add(fast_in(true), token);
    } else if (token == "truth") {
      // always present
    } else if (token == "povray") {
      add(povray_backend(), token);
      add(reference_raycast(truth_bits), token);
    } else if (token == "reference-raycast") {
      add(reference_raycast(truth_bits), token);
    } else if (token == "reference-f32in") {
      add(float32_inputs(), token);
    } else if (token == "fast-accurate" || token == "fast-fast") {
      add(fast_in(token == "fast-fast"), token);
    } else if (const auto bits = reference_bits(token)) {
      add(reference_at(*bits, false), token);
    } else {
      throw model::InputError("--backends", token,
                              "unknown backend (expected reference, fast, povray, truth, "
                              "reference-<bits>, reference-f32in, reference-raycast, "
                              "fast-accurate, fast-fast; "
                              "own renderers come with --backend 'cmd:…')");
    }
  }
  for (const std::string& value : commands) add(command_backend(value), value);
  return out;
}

}  // namespace shadeproof::harness
