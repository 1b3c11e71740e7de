// Shader assembly, compilation and linking (docs/mesa.md, "Your own shader").
//
// Every stage is compiled from: a #version line (the user's own, or 330 compatibility), the
// interpolation qualifier, the stage's declarations, shaders/interface.glsl, for shadeproof's
// own shaders shaders/lighting.glsl, then the body with its `main` renamed, then an epilogue
// whose main() calls it and adds what every program must do: the vertex stage passes the
// primitive id (texture coordinate 0), the fragment stage writes it and the view depth
// 1/gl_FragCoord.w to colour targets 1 and 2. `#line` keeps the compiler's line numbers the
// body's own.
#include "program.hpp"

#include "shadeproof/mesa/faults.hpp"
#include "shaders.hpp"
#include "shadeproof/model/errors.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <regex>
#include <stdexcept>
#include <vector>

namespace shadeproof::mesa::detail {
namespace {

const char* qualifier(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::smooth: return "smooth";
    case Interpolation::noperspective: return "noperspective";
    case Interpolation::flat: return "flat";
  }
  return "smooth";
}

constexpr const char* kVertexDeclarations =
    "SP_INTERPOLATION out vec3 sp_position;  // eye-space position\n"
    "SP_INTERPOLATION out vec3 sp_normal;    // eye-space normal, not renormalised\n";
constexpr const char* kFragmentDeclarations =
    "SP_INTERPOLATION in vec3 sp_position;\n"
    "SP_INTERPOLATION in vec3 sp_normal;\n"
    "layout(location = 0) out vec4 sp_colour;  // linear RGB; alpha is not used\n";
constexpr const char* kVertexEpilogue =
    "#undef main\n"
    "void main() {\n"
    "  sp_user_main();\n"
    "  gl_TexCoord[0] = gl_MultiTexCoord0;  // the primitive id + 1, as (lo, hi)\n"
    "}\n";
constexpr const char* kFragmentEpilogue =
    "#undef main\n"
    "layout(location = 1) out float sp_id;\n"
    "layout(location = 2) out float sp_depth;\n"
    "void main() {\n"
    "  sp_user_main();\n"
    "  sp_id = floor(gl_TexCoord[0].x + 0.5) + 4096.0 * floor(gl_TexCoord[0].y + 0.5);\n"
    "  sp_depth = 1.0 / gl_FragCoord.w;\n"
    "}\n";

struct Stage {
  GLenum type;
  std::string name;  // the file, for messages
  std::string body;
  bool ours;
};

// The body's own #version line (the first line starting with #version), or ours.
std::string assemble(const Stage& stage, Interpolation interpolation) {
  std::string version = "#version 330 compatibility";
  std::string body = stage.body;
  int body_first_line = 1;
  const std::regex version_line(R"(^[ \t]*#[ \t]*version[^\n]*)");
  std::smatch m;
  if (std::regex_search(body, m, version_line) &&
      body.find_first_not_of(" \t\r\n") == static_cast<std::size_t>(m.position(0))) {
    version = m.str(0);
    // Keep the line count: the version line becomes empty.
    body.replace(static_cast<std::size_t>(m.position(0)), static_cast<std::size_t>(m.length(0)),
                 "");
  }
  std::string out = version + "\n";
  out += std::string("#define SP_INTERPOLATION ") + qualifier(interpolation) + "\n";
  out += stage.type == GL_VERTEX_SHADER ? kVertexDeclarations : kFragmentDeclarations;
  out += kShader_interface_glsl;
  if (stage.ours) out += faults::mutate_shader(kShader_lighting_glsl);
  out += "#define main sp_user_main\n";
  out += "#line " + std::to_string(body_first_line) + "\n";
  out += stage.ours ? faults::mutate_shader(body) : body;
  out += "\n";
  out += stage.type == GL_VERTEX_SHADER ? kVertexEpilogue : kFragmentEpilogue;
  return out;
}

std::string info_log(GLuint object, bool program) {
  GLint length = 0;
  if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string text(static_cast<std::size_t>(std::max(length, 1)), '\0');
  if (program) glGetProgramInfoLog(object, length, nullptr, text.data());
  else glGetShaderInfoLog(object, length, nullptr, text.data());
  while (!text.empty() && (text.back() == '\0' || text.back() == '\n')) text.pop_back();
  return text;
}

// Mesa's messages read "0:LINE(COLUMN): error: …": the first error becomes the refusal.
[[noreturn]] void refuse(const Stage& stage, const std::string& log) {
  std::string where, problem = log;
  const std::regex error_line(R"((\d+):(\d+)\((\d+)\): error: ([^\n]*))");
  std::smatch m;
  if (std::regex_search(log, m, error_line)) {
    where = "line " + m.str(2);
    problem = "GLSL error: " + m.str(4);
  }
  if (!stage.ours) throw model::InputError(stage.name, where, problem);
  throw std::logic_error(stage.name + ": " + where + ": " + problem);
}

GLuint compile(const Stage& stage, Interpolation interpolation, std::string& messages) {
  const std::string source = assemble(stage, interpolation);
  const GLuint shader = glCreateShader(stage.type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  const std::string log = info_log(shader, false);
  if (ok != GL_TRUE) refuse(stage, log);
  if (!log.empty()) messages += stage.name + ": " + log + "\n";
  return shader;
}

}  // namespace

Interpolation interpolation_of(const model::Object& object) {
  if (object.shading == model::Shading::flat) return Interpolation::flat;
  return object.interpolation == model::Interpolation::screen ? Interpolation::noperspective
                                                              : Interpolation::smooth;
}

int GlProgram::location(const char* name) {
  auto [it, inserted] = locations_.try_emplace(name, -1);
  if (inserted) it->second = glGetUniformLocation(id_, name);
  return it->second;
}

GlProgram& Programs::get(Program program, Interpolation interpolation) {
  const auto key = std::pair{program, interpolation};
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;

  std::vector<Stage> stages;
  const std::string ours = "comparisons/mesa/shaders/";
  switch (program) {
    case Program::fixed_function:  // no vertex shader: OpenGL's own vertex processing
      stages.push_back({GL_FRAGMENT_SHADER, ours + "fixed_function.frag",
                        kShader_fixed_function_frag, true});
      break;
    case Program::vertex_lighting:
      stages.push_back({GL_VERTEX_SHADER, ours + "vertex_lighting.vert",
                        kShader_vertex_lighting_vert, true});
      stages.push_back({GL_FRAGMENT_SHADER, ours + "vertex_lighting.frag",
                        kShader_vertex_lighting_frag, true});
      break;
    case Program::pixel_lighting:
      stages.push_back({GL_VERTEX_SHADER, ours + "pixel_lighting.vert",
                        kShader_pixel_lighting_vert, true});
      stages.push_back({GL_FRAGMENT_SHADER, ours + "pixel_lighting.frag",
                        kShader_pixel_lighting_frag, true});
      break;
    case Program::user:
      if (user_vertex_.text.empty())
        stages.push_back({GL_VERTEX_SHADER, ours + "pixel_lighting.vert",
                          kShader_pixel_lighting_vert, true});
      else
        stages.push_back({GL_VERTEX_SHADER, user_vertex_.path, user_vertex_.text, false});
      stages.push_back({GL_FRAGMENT_SHADER, user_fragment_.path, user_fragment_.text, false});
      break;
  }
  const GLuint id = glCreateProgram();
  for (const Stage& stage : stages) {
    const GLuint shader = compile(stage, interpolation, messages_);
    glAttachShader(id, shader);
    glDeleteShader(shader);  // freed with the program
  }
  glLinkProgram(id);
  GLint ok = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const Stage& blame = stages.back();  // the fragment stage names the program
    const std::string log = info_log(id, true);
    if (program == Program::user) throw model::InputError(blame.name, "", "GLSL link error: " + log);
    throw std::logic_error(blame.name + ": GLSL link error: " + log);
  }
  return cache_.emplace(key, GlProgram(id)).first->second;
}

}  // namespace shadeproof::mesa::detail
