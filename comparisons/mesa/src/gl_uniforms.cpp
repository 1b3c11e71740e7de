// The scene's values as OpenGL state: fixed-function lights and materials (glLight,
// glMaterial), and the same values as the GLSL programs' uniforms (shaders/interface.glsl).
#include "gl_uniforms.hpp"

#include "limits.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

namespace shadeproof::mesa::detail {
namespace {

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

void uniform3(GlProgram& p, const char* name, const model::Color& c) {
  glUniform3f(p.location(name), static_cast<float>(c[0]), static_cast<float>(c[1]),
              static_cast<float>(c[2]));
}

}  // namespace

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

}  // namespace shadeproof::mesa::detail
