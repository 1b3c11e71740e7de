// OpenGL through Mesa as an independent reference (docs/mesa.md): the scene drawn headless with
// OSMesa by one of Mesa's two Gallium software drivers, llvmpipe or softpipe — two independent
// implementations of OpenGL. Flat and Gouraud objects whose terms OpenGL's fixed-function
// lighting (OpenGL 2.1 §2.14.1) expresses are lit by it; everything else by GLSL shaders written
// from the lecture's formulas (comparisons/mesa/shaders/), or by a user's own shaders.
//
// Every render runs in a child process: Mesa picks its driver once per process (GALLIUM_DRIVER
// is read when the first context is made), and a crash or hang in the driver or in a user's
// shader must not take the caller down. The child is killed at the time limit.
#pragma once

#include "shadeproof/model/fidelity.hpp"
#include "shadeproof/model/image.hpp"
#include "shadeproof/model/scene.hpp"

#include <string>
#include <vector>

namespace shadeproof::mesa {

using model::Fidelity;
using model::TermClass;

enum class Driver { llvmpipe, softpipe };
const char* to_string(Driver driver);

struct Options {
  Driver driver = Driver::llvmpipe;
  int threads = 0;                // llvmpipe's LP_NUM_THREADS; 0 = all cores
  double timeout_seconds = 120;   // the child is killed after this
  // A user's shaders (GLSL 3.30 compatibility, docs/mesa.md "Your own shader"): when
  // fragment_shader is set, every object is drawn with it (and with vertex_shader when set,
  // else with shadeproof's pixel-lighting vertex shader).
  std::string fragment_shader;
  std::string vertex_shader;
};

// How each object is drawn.
enum class Program {
  fixed_function,   // OpenGL's own per-vertex lighting, a pass-through fragment shader
  vertex_lighting,  // shadeproof's GLSL, lit per vertex (flat and Gouraud)
  pixel_lighting,   // shadeproof's GLSL, lit per pixel (Phong shading)
  user              // the user's shaders
};
const char* to_string(Program program);

// The program each object is drawn with (in scene order; analytic spheres are not
// expressible and get pixel_lighting here).
std::vector<Program> choose_programs(const model::Scene& scene, const Options& options);

// Every term the scene uses and how Mesa expresses it with these options. Deterministic.
std::vector<TermClass> classify(const model::Scene& scene, const Options& options = {});

struct Log {
  std::string renderer;      // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;       // GL_VERSION
  std::string glsl_version;  // GL_SHADING_LANGUAGE_VERSION
  std::vector<TermClass> terms;
  std::vector<Program> programs;  // per object
  double setup_seconds = 0;  // context, framebuffer, shader compilation
  double seconds = 0;        // the frame: upload, draw, glFinish, read back
  std::string messages;      // what the driver and the shader compiler said
};

// Whether Mesa can make a context with this driver; *why: its GL_RENDERER and GL_VERSION, or
// what is wrong. Runs a child process (~0.1 s).
bool available(Driver driver, std::string* why);

// Renders the scene. R, G, B from a float32 colour target with every clamp off; coverage,
// primitive id and depth (1/gl_FragCoord.w, the view depth) from two more float targets.
// Metadata: shadeproof:gl_renderer, shadeproof:gl_version, shadeproof:glsl_version,
// shadeproof:gl_driver, shadeproof:mesa_programs, shadeproof:mesa_setup_seconds.
// Throws model::NotExpressible naming the first term that is not expressible,
// model::BackendUnavailable when no context can be made, model::InputError naming the shader
// file and line when a user's shader does not compile or link, model::IoError when the child
// fails or is killed at the time limit.
model::Image render(const model::Scene& scene, const Options& options, Log* log = nullptr);

}  // namespace shadeproof::mesa
