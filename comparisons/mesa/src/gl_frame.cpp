// FrameSession, render_frame: the scene drawn by OpenGL. The pipeline, in order:
//   context      OSMesa, compatibility profile (llvmpipe: 4.5, softpipe: 3.3), every clamp off
//   framebuffer  RGBA32F colour, R32F primitive id + 1, R32F view depth, DEPTH_COMPONENT32F
//   transform    vertices and lights already in eye space (geometry.cpp); modelview identity,
//                the projection of docs/conventions.md with y flipped so that window row 0
//                is the image's top row (front faces are then clockwise: glFrontFace(GL_CW))
//   set-up       upload the vertex buffer, draw once (llvmpipe compiles shaders on first use);
//                a session keeps all of the above and draws as many frames as asked
//   draw         clear, then object by object in scene order (GL_LESS: on equal depth the lower id wins);
//                fixed function: glLight/glMaterial, GL_NORMALIZE, first-vertex provoking;
//                GLSL: the same values as uniforms (shaders/interface.glsl); gl_uniforms.cpp
//   read back    glFinish, glReadPixels of the three targets as float
#include "gl_frame.hpp"

#include "geometry.hpp"
#include "gl_uniforms.hpp"
#include "shadeproof/model/errors.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace shadeproof::mesa::detail {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Context {
  OSMesaContext context = nullptr;
  std::vector<float> dummy = std::vector<float>(4);  // the default framebuffer is not drawn
  Context() {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                              OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context == nullptr)
      throw model::BackendUnavailable("OSMesaCreateContextAttribs failed (compatibility profile)");
    if (!OSMesaMakeCurrent(context, dummy.data(), GL_FLOAT, 1, 1)) {
      OSMesaDestroyContext(context);
      throw model::BackendUnavailable("OSMesaMakeCurrent failed");
    }
  }
  ~Context() { OSMesaDestroyContext(context); }
  // Several sessions may live in one process: each draws in its own context.
  void make_current() {
    if (OSMesaGetCurrentContext() != context &&
        !OSMesaMakeCurrent(context, dummy.data(), GL_FLOAT, 1, 1))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
};

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

void fill_strings(Log& log) {
  log.renderer = gl_string(GL_RENDERER);
  log.version = gl_string(GL_VERSION);
  log.glsl_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
}

void check(const char* stage) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error(std::string("OpenGL error 0x") + [&] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%x", error);
      return std::string(hex);
    }() + " after " + stage);
}

constexpr GLenum kTargets[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};

void clear(const model::Color& background) {
  const float colour[4] = {static_cast<float>(background[0]), static_cast<float>(background[1]),
                           static_cast<float>(background[2]), 0.0f};
  const float zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, colour);
  glClearBufferfv(GL_COLOR, 1, zero);
  glClearBufferfv(GL_COLOR, 2, zero);
  const float far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
}

void make_framebuffer(int width, int height) {
  GLuint framebuffer = 0, buffers[4];
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(4, buffers);
  const GLenum formats[4] = {GL_RGBA32F, GL_R32F, GL_R32F, GL_DEPTH_COMPONENT32F};
  const GLenum attachments[4] = {kTargets[0], kTargets[1], kTargets[2], GL_DEPTH_ATTACHMENT};
  for (int k = 0; k < 4; ++k) {
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[k]);
    glRenderbufferStorage(GL_RENDERBUFFER, formats[k], width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[k], GL_RENDERBUFFER, buffers[k]);
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the float framebuffer is incomplete");
  glDrawBuffers(3, kTargets);
  glClampColor(GL_CLAMP_VERTEX_COLOR, GL_FALSE);
  glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_FALSE);
  glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
  glViewport(0, 0, width, height);
  check("making the framebuffer");
}

void set_cull(model::Cull cull) {
  if (cull == model::Cull::none) {
    glDisable(GL_CULL_FACE);
    return;
  }
  glEnable(GL_CULL_FACE);
  glCullFace(cull == model::Cull::back ? GL_BACK : GL_FRONT);
}

void upload(const Geometry& g) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.vertices.size() * sizeof(Vertex)),
               g.vertices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(Vertex, raster)));
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glClientActiveTexture(GL_TEXTURE0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(Vertex, id_parts)));
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(3, GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
  glClientActiveTexture(GL_TEXTURE0);
  check("uploading the vertices");
}

void draw(const model::Scene& scene, const Geometry& g, Programs& programs) {
  for (const Draw& d : g.draws) {
    const model::Object& object = scene.objects[d.object];
    const model::Material& m = scene.materials[static_cast<std::size_t>(object.material)];
    GlProgram& p = programs.get(d.program, interpolation_of(object));
    glUseProgram(p.id());
    set_cull(object.cull);
    if (d.program == Program::fixed_function) {
      glEnable(GL_LIGHTING);
      glShadeModel(object.shading == model::Shading::flat ? GL_FLAT : GL_SMOOTH);
      set_fixed_function_material(m);
    } else {
      glDisable(GL_LIGHTING);
      if (!p.lights_set) set_scene_uniforms(p, scene, g);
      set_material_uniforms(p, object, m);
    }
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(d.first), static_cast<GLsizei>(d.count));
  }
  check("drawing");
}

void read_target(int target, GLenum format, int w, int h, float* out) {
  glReadBuffer(kTargets[target]);
  glReadPixels(0, 0, w, h, format, GL_FLOAT, out);
}

// The GL state every frame shares, set once per context.
void set_pipeline_state(const Geometry& g) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_NORMALIZE);
  glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
  glFrontFace(GL_CW);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(g.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

}  // namespace

// Members in order of construction; the context goes last (the programs live in it).
struct FrameSession::State {
  const model::Scene& scene;
  Context context;
  Geometry geometry;
  Programs programs;
  State(const model::Scene& s, const UserShader& vertex, const UserShader& fragment)
      : scene(s), programs(vertex, fragment) {}
};

FrameSession::FrameSession(const model::Scene& scene, const std::vector<Program>& programs,
                           const UserShader& vertex, const UserShader& fragment, Log& log) {
  const auto setup_start = Clock::now();
  state_ = std::make_unique<State>(scene, vertex, fragment);
  fill_strings(log);
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (scene.camera.width > max_size || scene.camera.height > max_size)
    throw model::NotExpressible("image size: " + log.renderer + " renders at most " +
                                std::to_string(max_size) + " pixels a side");
  Geometry& g = state_->geometry;
  g = build_geometry(scene, programs);
  make_framebuffer(scene.camera.width, scene.camera.height);
  set_pipeline_state(g);
  set_fixed_function_lights(scene, g);
  upload(g);
  g.vertices = {};  // the driver holds its copy; a million triangles are 130 MB
  draw();           // llvmpipe compiles each shader variant on first use
  log.setup_seconds = since(setup_start);
  log.messages = state_->programs.messages();
}

FrameSession::~FrameSession() = default;

void FrameSession::draw() {
  state_->context.make_current();
  clear(state_->scene.background);
  detail::draw(state_->scene, state_->geometry, state_->programs);
  glFinish();
}

void FrameSession::read_colour(std::vector<float>& rgba) {
  state_->context.make_current();
  const int w = state_->scene.camera.width, h = state_->scene.camera.height;
  rgba.resize(4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  read_target(0, GL_RGBA, w, h, rgba.data());
  check("reading back the colour");
}

model::Image FrameSession::read_back() {
  const int w = state_->scene.camera.width, h = state_->scene.camera.height;
  model::Image image(w, h);
  const std::size_t n = image.pixel_count();
  std::vector<float> colour, id(n), depth(n);
  read_colour(colour);
  read_target(1, GL_RED, w, h, id.data());
  read_target(2, GL_RED, w, h, depth.data());
  check("reading back");
  // Window row 0 is the image's top row (the projection flips y): no reordering.
  for (std::size_t k = 0; k < n; ++k) {
    const bool covered = id[k] >= 1.0f;
    image.r[k] = colour[4 * k];
    image.g[k] = colour[4 * k + 1];
    image.b[k] = colour[4 * k + 2];
    image.coverage[k] = covered ? 1.0f : 0.0f;
    image.id[k] = covered ? static_cast<std::uint32_t>(id[k]) : 0u;
    image.depth[k] = covered ? depth[k] : std::numeric_limits<float>::infinity();
  }
  return image;
}

Log probe_context() {
  Context context;
  Log log;
  fill_strings(log);
  return log;
}

model::Image render_frame(const model::Scene& scene, const std::vector<Program>& programs,
                          const UserShader& vertex, const UserShader& fragment, Log& log) {
  FrameSession session(scene, programs, vertex, fragment, log);
  const auto frame_start = Clock::now();
  session.draw();
  model::Image image = session.read_back();
  log.seconds = since(frame_start);
  return image;
}

}  // namespace shadeproof::mesa::detail
