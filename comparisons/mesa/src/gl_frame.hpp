// Frames with OSMesa, in this process (the child of child.cpp, or a benchmark): context,
// framebuffer, programs, draws, read-back.
#pragma once

#include "program.hpp"
#include "shadeproof/mesa/mesa_backend.hpp"

#include <memory>
#include <vector>

namespace shadeproof::mesa::detail {

// GL_RENDERER, GL_VERSION and GL_SHADING_LANGUAGE_VERSION of a fresh context; throws
// model::BackendUnavailable when none can be made.
Log probe_context();

// One scene made ready to draw, as often as wanted: its own OSMesa context with the float
// framebuffer, the vertices uploaded once, the programs compiled, one frame drawn (llvmpipe
// compiles each shader variant on first use). The driver is whatever GALLIUM_DRIVER said when
// this process made its first context. `scene` must outlive the session. Throws as
// render_frame does.
class FrameSession {
 public:
  // Fills log's renderer strings, setup_seconds and messages.
  FrameSession(const model::Scene& scene, const std::vector<Program>& programs,
               const UserShader& vertex, const UserShader& fragment, Log& log);
  ~FrameSession();
  FrameSession(const FrameSession&) = delete;
  FrameSession& operator=(const FrameSession&) = delete;

  // One frame: clear, every object in scene order, glFinish.
  void draw();
  // The colour target as RGBA float, top row first (4 floats a pixel; resized to fit).
  void read_colour(std::vector<float>& rgba);
  // All three targets: colour, coverage and primitive id, depth.
  model::Image read_back();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Renders the scene into an image with a session of its own; fills log (renderer, timings,
// messages).
model::Image render_frame(const model::Scene& scene, const std::vector<Program>& programs,
                          const UserShader& vertex, const UserShader& fragment, Log& log);

}  // namespace shadeproof::mesa::detail
