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

// "<prefix><NAME>", NAME non-empty of a-z, 0-9, _ and -. Bounded: the name becomes file names
// (NAME.exr, A--B.heat.png) in the scene's folder.
bool is_prefixed_name(const std::string& name, std::string_view prefix) {
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() ||
      name.size() > model::kMaxNameBytes)
    return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                     [](char c) {
                       return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                              c == '-';
                     });
}

bool is_command_name(const std::string& name) {
  return name == "cmd" || is_prefixed_name(name, "cmd-");
}

bool is_user_shader_name(const std::string& name) { return is_prefixed_name(name, "glsl-"); }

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

// OpenGL through Mesa, with one Gallium driver: float32 arithmetic, raster visibility.
Configuration mesa_with(const std::string& driver) {
  Configuration c;
  c.name = "mesa-" + driver;
  c.backend = BackendKind::mesa;
  c.gl_driver = driver;
  c.precision_bits = 24;
  c.label = "OpenGL, Mesa " + driver;
  return c;
}

// "NAME=mesa-glsl:FRAG[,VERT]": the user's shaders, drawn by llvmpipe.
Configuration user_shader(const std::string& value) {
  const auto equals = value.find('=');
  const std::string spec = equals == std::string::npos ? value : value.substr(equals + 1);
  Configuration c = mesa_with("llvmpipe");
  c.name = equals == std::string::npos ? "" : "glsl-" + value.substr(0, equals);
  if (spec.rfind("mesa-glsl:", 0) != 0 || !is_user_shader_name(c.name)) {
    throw model::InputError("--backend", value,
                            "expected 'NAME=mesa-glsl:FRAGMENT[,VERTEX]' (NAME of a-z, 0-9, _ "
                            "and -)");
  }
  const std::string files = spec.substr(10);
  const auto comma = files.find(',');
  c.fragment_shader = files.substr(0, comma);
  if (comma != std::string::npos) c.vertex_shader = files.substr(comma + 1);
  if (c.fragment_shader.empty() || (comma != std::string::npos && c.vertex_shader.empty()))
    throw model::InputError("--backend", value, "a shader file name is empty");
  c.label = "OpenGL, Mesa llvmpipe, shaders " + c.fragment_shader +
            (c.vertex_shader.empty() ? "" : ", " + c.vertex_shader);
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
         name == "povray" || name == "fast-accurate" || name == "fast-fast" ||
         name == "mesa-llvmpipe" || name == "mesa-softpipe" ||
         reference_bits(name).has_value() || is_command_name(name) ||
         is_user_shader_name(name);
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
    if (present && (c.backend == BackendKind::command || !c.fragment_shader.empty())) {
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
    } else if (token == "mesa") {
      add(mesa_with("llvmpipe"), token);
      add(mesa_with("softpipe"), token);
    } else if (token == "mesa-llvmpipe" || token == "mesa-softpipe") {
      add(mesa_with(token.substr(5)), token);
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
                              "unknown backend (expected reference, fast, povray, mesa, truth, "
                              "reference-<bits>, reference-f32in, reference-raycast, "
                              "fast-accurate, fast-fast, mesa-llvmpipe, mesa-softpipe; "
                              "own renderers come with --backend 'cmd:…', own shaders with "
                              "--backend 'NAME=mesa-glsl:FRAG[,VERT]')");
    }
  }
  for (const std::string& value : commands) {
    const bool shader = value.find("=mesa-glsl:") != std::string::npos &&
                        value.find("cmd:") == std::string::npos;
    add(shader ? user_shader(value) : command_backend(value), value);
  }
  return out;
}

}  // namespace shadeproof::harness
