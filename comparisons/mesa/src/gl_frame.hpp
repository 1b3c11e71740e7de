// One frame with OSMesa, in this process (the child of child.cpp): context, framebuffer,
// programs, draws, read-back.
#pragma once

#include "program.hpp"
#include "shadeproof/mesa/mesa_backend.hpp"

namespace shadeproof::mesa::detail {

// GL_RENDERER, GL_VERSION and GL_SHADING_LANGUAGE_VERSION of a fresh context; throws
// model::BackendUnavailable when none can be made.
Log probe_context();

// Renders the scene into an image; fills log (renderer, timings, messages). The driver is
// whatever GALLIUM_DRIVER said when this process made its first context.
model::Image render_frame(const model::Scene& scene, const std::vector<Program>& programs,
                          const UserShader& vertex, const UserShader& fragment, Log& log);

}  // namespace shadeproof::mesa::detail
