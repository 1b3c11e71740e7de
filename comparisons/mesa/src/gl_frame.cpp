// render_frame: the scene drawn by OpenGL. The pipeline, in order:
//   context      OSMesa, compatibility profile (llvmpipe: 4.5, softpipe: 3.3), every clamp off
//   framebuffer  RGBA32F colour, R32F primitive id + 1, R32F view depth, DEPTH_COMPONENT32F
//   transform    vertices and lights already in eye space (geometry.cpp); modelview identity,
//                the projection of docs/conventions.md with y flipped so that window row 0
//                is the image's top row (front faces are then clockwise: glFrontFace(GL_CW))
//   set-up       upload the vertex buffer, draw once (llvmpipe compiles shaders on first use)
//   draw         clear, then object by object in scene order (GL_LESS: on equal depth the lower id wins);
//                fixed function: glLight/glMaterial, GL_NORMALIZE, first-vertex provoking;
//                GLSL: the same values as uniforms (shaders/interface.glsl)
//   read back    glFinish, glReadPixels of the three targets as float
#include "gl_frame.hpp"

#include "geometry.hpp"
#include "limits.hpp"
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
    if (!OSMesaMakeCurrent(context, dummy.data(), GL_FLOAT, 1, 1))
      throw model::BackendUnavailable("OSMesaMakeCurrent failed");
  }
  ~Context() { OSMesaDestroyContext(context); }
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

void rgba(const float* rgb, float alpha, float out[4]) {
  out[0] = rgb[0];
  out[1] = rgb[1];
  out[2] = rgb[2];
  out[3] = alpha;
}

void rgba(const model::Color& c, float out[4]) {
  for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(c[k]);
  out[3] = 1.0f;
}

// The lights of fixed-function lighting, given in eye space under an identity modelview.
void set_fixed_function_lights(const model::Scene& scene, const Geometry& g) {
  float v[4];
  rgba(scene.global_ambient, v);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, scene.viewer == model::Viewer::local);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, scene.two_sided);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  for (std::size_t i = 0; i < g.lights.size() && i < kFixedFunctionLights; ++i) {
    const EyeLight& light = g.lights[i];
    const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
    glEnable(id);
    glLightfv(id, GL_POSITION, light.position);
    rgba(light.ambient, 1.0f, v);
    glLightfv(id, GL_AMBIENT, v);
    rgba(light.diffuse, 1.0f, v);
    glLightfv(id, GL_DIFFUSE, v);
    rgba(light.specular, 1.0f, v);
    glLightfv(id, GL_SPECULAR, v);
    glLightf(id, GL_CONSTANT_ATTENUATION, light.attenuation[0]);
    glLightf(id, GL_LINEAR_ATTENUATION, light.attenuation[1]);
    glLightf(id, GL_QUADRATIC_ATTENUATION, light.attenuation[2]);
  }
}

void set_fixed_function_material(const model::Material& m) {
  float v[4];
  const GLenum faces = GL_FRONT_AND_BACK;
  rgba(m.ambient, v);
  glMaterialfv(faces, GL_AMBIENT, v);
  rgba(m.diffuse, v);
  glMaterialfv(faces, GL_DIFFUSE, v);  // its alpha, 1, is the fragment's alpha
  rgba(m.specular_model == model::SpecularModel::none ? model::Color::Zero() : m.specular, v);
  glMaterialfv(faces, GL_SPECULAR, v);
  rgba(m.emission, v);
  glMaterialfv(faces, GL_EMISSION, v);
  glMaterialf(faces, GL_SHININESS, static_cast<float>(m.shininess));
}

void uniform3(GlProgram& p, const char* name, const model::Color& c) {
  glUniform3f(p.location(name), static_cast<float>(c[0]), static_cast<float>(c[1]),
              static_cast<float>(c[2]));
}

// Scene-wide uniforms: lights, viewer, environment, the eye's frame.
void set_scene_uniforms(GlProgram& p, const model::Scene& scene, const Geometry& g) {
  const int n = static_cast<int>(g.lights.size());
  glUniform1i(p.location("sp_light_count"), n);
  std::vector<float> position, ambient, diffuse, specular, attenuation;
  for (const EyeLight& light : g.lights) {
    position.insert(position.end(), light.position, light.position + 4);
    ambient.insert(ambient.end(), light.ambient, light.ambient + 3);
    diffuse.insert(diffuse.end(), light.diffuse, light.diffuse + 3);
    specular.insert(specular.end(), light.specular, light.specular + 3);
    attenuation.insert(attenuation.end(), light.attenuation, light.attenuation + 4);
  }
  if (n > 0) {
    glUniform4fv(p.location("sp_light_position"), n, position.data());
    glUniform3fv(p.location("sp_light_ambient"), n, ambient.data());
    glUniform3fv(p.location("sp_light_diffuse"), n, diffuse.data());
    glUniform3fv(p.location("sp_light_specular"), n, specular.data());
    glUniform4fv(p.location("sp_light_attenuation"), n, attenuation.data());
  }
  uniform3(p, "sp_global_ambient", scene.global_ambient);
  glUniform1i(p.location("sp_local_viewer"), scene.viewer == model::Viewer::local);
  glUniform1i(p.location("sp_two_sided"), scene.two_sided);
  const model::Environment& env = scene.environment;
  glUniform1i(p.location("sp_environment"), env.kind == model::EnvironmentKind::sky);
  uniform3(p, "sp_env_zenith", env.zenith);
  uniform3(p, "sp_env_horizon", env.horizon);
  uniform3(p, "sp_env_ground", env.ground);
  uniform3(p, "sp_env_checker", env.checker);
  glUniform1i(p.location("sp_env_cells"), env.checker_cells);
  float eye_to_world[9];  // column-major: column j is eye axis j in the world
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      eye_to_world[3 * col + row] = static_cast<float>(g.world_to_eye(col, row));
  glUniformMatrix3fv(p.location("sp_eye_to_world"), 1, GL_FALSE, eye_to_world);
  uniform3(p, "sp_eye_world", g.eye);
  p.lights_set = true;
}

void set_material_uniforms(GlProgram& p, const model::Object& object, const model::Material& m) {
  uniform3(p, "sp_ambient", m.ambient);
  uniform3(p, "sp_diffuse", m.diffuse);
  uniform3(p, "sp_specular", m.specular);
  uniform3(p, "sp_emission", m.emission);
  glUniform1f(p.location("sp_shininess"), static_cast<float>(m.shininess));
  const int model_code = m.specular_model == model::SpecularModel::none    ? 0
                         : m.specular_model == model::SpecularModel::phong ? 1
                         : m.specular_model == model::SpecularModel::blinn ? 2
                                                                          : 3;
  glUniform1i(p.location("sp_specular_model"), m.specular.isZero(0.0) ? 0 : model_code);
  glUniform1f(p.location("sp_roughness"), static_cast<float>(m.cook_torrance.roughness));
  glUniform1i(p.location("sp_distribution"),
              m.cook_torrance.distribution == model::Distribution::ggx);
  glUniform1i(p.location("sp_fresnel"), m.cook_torrance.fresnel == model::FresnelForm::schlick);
  uniform3(p, "sp_f0", m.cook_torrance.f0);
  glUniform1f(p.location("sp_reflect"), static_cast<float>(m.reflect));
  glUniform1f(p.location("sp_refract"), static_cast<float>(m.refract));
  glUniform1f(p.location("sp_ior"), static_cast<float>(m.ior));
  glUniform1i(p.location("sp_texture"), m.texture.kind == model::TextureKind::checker);
  uniform3(p, "sp_texture_color0", m.texture.colors[0]);
  uniform3(p, "sp_texture_color1", m.texture.colors[1]);
  glUniform1f(p.location("sp_texture_size"), static_cast<float>(m.texture.size));
  const int shading = object.shading == model::Shading::flat      ? 0
                      : object.shading == model::Shading::gouraud ? 1
                                                                  : 2;
  glUniform1i(p.location("sp_shading"), shading);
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

model::Image read_back(const model::Scene& scene) {
  const int w = scene.camera.width, h = scene.camera.height;
  model::Image image(w, h);
  const std::size_t n = image.pixel_count();
  std::vector<float> colour(4 * n), id(n), depth(n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(kTargets[0]);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, colour.data());
  glReadBuffer(kTargets[1]);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, id.data());
  glReadBuffer(kTargets[2]);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, depth.data());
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

}  // namespace

Log probe_context() {
  Context context;
  Log log;
  fill_strings(log);
  return log;
}

model::Image render_frame(const model::Scene& scene, const std::vector<Program>& programs,
                          const UserShader& vertex, const UserShader& fragment, Log& log) {
  const auto setup_start = Clock::now();
  Context context;
  fill_strings(log);
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (scene.camera.width > max_size || scene.camera.height > max_size)
    throw model::NotExpressible("image size: " + log.renderer + " renders at most " +
                                std::to_string(max_size) + " pixels a side");
  const Geometry g = build_geometry(scene, programs);
  make_framebuffer(scene.camera.width, scene.camera.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_NORMALIZE);
  glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
  glFrontFace(GL_CW);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(g.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  set_fixed_function_lights(scene, g);
  Programs compiled(vertex, fragment);
  upload(g);
  // One frame before the clock starts: llvmpipe compiles each shader variant on first use.
  clear(scene.background);
  draw(scene, g, compiled);
  glFinish();
  log.setup_seconds = since(setup_start);

  const auto frame_start = Clock::now();
  clear(scene.background);
  draw(scene, g, compiled);
  glFinish();
  model::Image image = read_back(scene);
  log.seconds = since(frame_start);
  log.messages = compiled.messages();
  return image;
}

}  // namespace shadeproof::mesa::detail
