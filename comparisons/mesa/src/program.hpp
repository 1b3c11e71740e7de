// GLSL programs: shadeproof's shaders and a user's, assembled around the one interface
// (shaders/interface.glsl) and an epilogue that writes the primitive id and the depth, so
// that every program, a user's too, fills the same three colour targets.
#pragma once

#include "shadeproof/mesa/mesa_backend.hpp"

#include <map>
#include <string>
#include <utility>

namespace shadeproof::mesa::detail {

// How the eye-space position, normal and colour are interpolated for one object.
enum class Interpolation { smooth, noperspective, flat };
Interpolation interpolation_of(const model::Object& object);

// A user's shader as read from its file.
struct UserShader {
  std::string path;  // for messages
  std::string text;  // empty: not given
};

class GlProgram {
 public:
  explicit GlProgram(unsigned id) : id_(id) {}
  unsigned id() const { return id_; }
  int location(const char* name);  // -1 when the program does not use it
  bool lights_set = false;         // the scene-wide uniforms are set once per program

 private:
  unsigned id_;
  std::map<std::string, int> locations_;
};

// Compiles each (program, interpolation) pair once, on first use. A user's shader that does not
// compile or link throws model::InputError(file, "line N", the compiler's message); one of
// shadeproof's own throws std::logic_error (a defect).
class Programs {
 public:
  Programs(UserShader vertex, UserShader fragment)
      : user_vertex_(std::move(vertex)), user_fragment_(std::move(fragment)) {}
  GlProgram& get(Program program, Interpolation interpolation);
  const std::string& messages() const { return messages_; }  // compiler warnings

 private:
  UserShader user_vertex_, user_fragment_;
  std::map<std::pair<Program, Interpolation>, GlProgram> cache_;
  std::string messages_;
};

}  // namespace shadeproof::mesa::detail
