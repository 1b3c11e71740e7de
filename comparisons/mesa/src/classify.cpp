// choose_programs, classify: which OpenGL path draws each object, and how exactly each term of
// the scene is expressed (docs/mesa.md, "The mapping").
#include "limits.hpp"
#include "shadeproof/mesa/mesa_backend.hpp"

#include <algorithm>
#include <set>

namespace shadeproof::mesa {
namespace {

using model::Fidelity;

// Fixed-function lighting (OpenGL 2.1 §2.14.1) computes, per vertex,
//   e_cm + a_cm⊗a_cs + Σ att_i·(a_cm⊗a_cli + (n·VP)⊙ d_cm⊗d_cli + f_i (n⊙h)^s_rm s_cm⊗s_cli)
// with att_i = 1/(k0 + k1·d + k2·d²) and h = VP + (0,0,1) or VP + P→eye (local viewer): the
// lecture's equation with Blinn's specular, exactly, for the terms below.
bool fixed_function_expresses(const model::Scene& scene, const model::Object& object) {
  if (object.shading == model::Shading::phong) return false;
  if (object.interpolation == model::Interpolation::screen &&
      object.shading == model::Shading::gouraud)
    return false;  // fixed function interpolates perspective-correct only
  if (scene.lights.size() > kFixedFunctionLights) return false;
  for (const model::Light& light : scene.lights)
    if (light.attenuation.clamp) return false;  // min(…, 1) has no fixed-function form
  const model::Material& m = scene.materials[static_cast<std::size_t>(object.material)];
  if (m.texture.kind != model::TextureKind::none) return false;
  if (m.reflect > 0 || m.refract > 0) return false;
  if (m.specular.isZero(0.0)) return true;
  return m.specular_model == model::SpecularModel::none ||
         (m.specular_model == model::SpecularModel::blinn && m.shininess <= kMaxFixedShininess);
}

bool material_in_use(const model::Scene& scene, std::size_t index) {
  return std::any_of(scene.objects.begin(), scene.objects.end(), [&](const model::Object& o) {
    return static_cast<std::size_t>(o.material) == index;
  });
}

struct Terms {
  std::vector<model::TermClass> list;
  std::set<std::string> seen;
  void add(std::string term, Fidelity fidelity, std::string why) {
    if (seen.insert(term).second) list.push_back({std::move(term), fidelity, std::move(why)});
  }
};

void classify_lights(const model::Scene& scene, const std::vector<Program>& programs,
                     Terms& terms) {
  const bool any_fixed = std::count(programs.begin(), programs.end(),
                                    Program::fixed_function) > 0;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const model::Light& light = scene.lights[i];
    const std::string name = "light " + std::to_string(i);
    if (light.type == model::LightType::directional) {
      terms.add("directional " + name, Fidelity::exact, "position (L, 0) in eye space");
      continue;
    }
    terms.add("point " + name, Fidelity::exact, "position (S, 1) in eye space");
    const model::Attenuation& a = light.attenuation;
    switch (a.form) {
      case model::AttenuationForm::none: break;
      case model::AttenuationForm::inverse_square:
        terms.add("attenuation 1/d² on " + name, Fidelity::exact,
                  any_fixed ? "GL_QUADRATIC_ATTENUATION 1, the others 0" : "GLSL");
        break;
      case model::AttenuationForm::polynomial:
        terms.add(std::string(a.clamp ? "attenuation min(1/(k0+k1·d+k2·d²), 1)"
                                      : "attenuation 1/(k0+k1·d+k2·d²)") + " on " + name,
                  Fidelity::exact,
                  a.clamp ? "GLSL (fixed function has no clamp)"
                          : "GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION, or GLSL");
        break;
    }
  }
  if (scene.lights.size() > kMaxLights) {
    terms.add(std::to_string(scene.lights.size()) + " lights", Fidelity::not_expressible,
              "shadeproof's shaders take at most " + std::to_string(kMaxLights) + " lights");
  }
}

void classify_material(const model::Material& m, Terms& terms) {
  if (!m.emission.isZero(0.0)) terms.add("emission E", Fidelity::exact, "GL_EMISSION / GLSL");
  if (!m.ambient.isZero(0.0)) terms.add("ambient Ka⊗Ia", Fidelity::exact, "GL_AMBIENT / GLSL");
  if (!m.diffuse.isZero(0.0))
    terms.add("diffuse Kd⊗Id·max(N·L,0)", Fidelity::exact, "GL_DIFFUSE / GLSL");
  if (m.texture.kind == model::TextureKind::checker)
    terms.add("checker texture", Fidelity::approximate,
              "GLSL, at the world position formed in float32 from the eye-space point (cell "
              "boundaries move by float32 rounding)");
  if (!m.specular.isZero(0.0)) {
    switch (m.specular_model) {
      case model::SpecularModel::none: break;
      case model::SpecularModel::phong:
        terms.add("Phong specular max(R·V,0)ⁿ", Fidelity::exact, "GLSL");
        break;
      case model::SpecularModel::blinn:
        terms.add("Blinn specular max(N·H,0)ⁿ", Fidelity::exact,
                  m.shininess <= kMaxFixedShininess ? "GL_SPECULAR, GL_SHININESS, or GLSL"
                                                    : "GLSL (GL_SHININESS is limited to 128)");
        break;
      case model::SpecularModel::cook_torrance:
        terms.add(std::string("Cook–Torrance specular (") +
                      (m.cook_torrance.distribution == model::Distribution::beckmann ? "Beckmann"
                                                                                     : "GGX") +
                      ", " +
                      (m.cook_torrance.fresnel == model::FresnelForm::exact ? "exact"
                                                                            : "Schlick") +
                      " Fresnel)",
                  Fidelity::exact, "GLSL");
        break;
    }
  }
  if (m.reflect > 0)
    terms.add("reflection weight·env(R_v)", Fidelity::exact, "GLSL, the analytic environment");
  if (m.refract > 0)
    terms.add("refraction weight·env(T_v)", Fidelity::exact,
              "GLSL, Snell's law with total internal reflection, the analytic environment");
}

void classify_object(const model::Scene& scene, const model::Object& object, Program program,
                     Terms& terms) {
  if (object.kind == model::ObjectKind::sphere) {
    terms.add("analytic sphere", Fidelity::not_expressible,
              "OpenGL rasterizes triangles; an implicit surface needs ray casting");
    return;
  }
  switch (object.shading) {
    case model::Shading::flat:
      terms.add("flat shading", Fidelity::exact,
                "lit at the first vertex with the face normal, GL_FIRST_VERTEX_CONVENTION");
      break;
    case model::Shading::gouraud:
      terms.add("Gouraud shading", Fidelity::exact,
                program == Program::fixed_function ? "fixed-function per-vertex lighting"
                                                   : "GLSL per-vertex lighting");
      break;
    case model::Shading::phong:
      terms.add("Phong shading", Fidelity::exact,
                "GLSL: position and normal interpolated, renormalised, lit per pixel");
      break;
  }
  if (object.interpolation == model::Interpolation::screen)
    terms.add("screen-space interpolation", Fidelity::exact, "GLSL noperspective");
  if (object.cull != model::Cull::none)
    terms.add("culling", Fidelity::exact, "GL_CULL_FACE (window-space orientation)");
  if (scene.two_sided && program == Program::fixed_function &&
      object.shading == model::Shading::gouraud) {
    terms.add("two-sided lighting (fixed function)", Fidelity::approximate,
              "GL_LIGHT_MODEL_TWO_SIDE turns every normal of a triangle by the triangle's "
              "window-space facing; the lecture turns each normal toward the viewer (N·V < 0) "
              "where it is used");
  }
}

}  // namespace

const char* to_string(Driver driver) {
  return driver == Driver::llvmpipe ? "llvmpipe" : "softpipe";
}

const char* to_string(Program program) {
  switch (program) {
    case Program::fixed_function: return "fixed-function";
    case Program::vertex_lighting: return "glsl-vertex";
    case Program::pixel_lighting: return "glsl-pixel";
    case Program::user: return "user";
  }
  return "?";
}

std::vector<Program> choose_programs(const model::Scene& scene, const Options& options) {
  std::vector<Program> out;
  out.reserve(scene.objects.size());
  for (const model::Object& object : scene.objects) {
    if (!options.fragment_shader.empty()) out.push_back(Program::user);
    else if (object.kind == model::ObjectKind::sphere ||
             object.shading == model::Shading::phong)
      out.push_back(Program::pixel_lighting);
    else if (fixed_function_expresses(scene, object)) out.push_back(Program::fixed_function);
    else out.push_back(Program::vertex_lighting);
  }
  return out;
}

std::vector<model::TermClass> classify(const model::Scene& scene, const Options& options) {
  const std::vector<Program> programs = choose_programs(scene, options);
  Terms terms;
  terms.add("camera", Fidelity::exact,
            "the same projection and pixel centres; vertices given in eye space, snapped by "
            "the driver to 8 sub-pixel bits from float32 window coordinates");
  if (scene.camera.width > kMaxImageSide || scene.camera.height > kMaxImageSide)
    terms.add("image size", Fidelity::not_expressible,
              "Mesa's largest renderbuffer is " + std::to_string(kMaxImageSide) + " pixels a side");
  if (model::primitive_count(scene) > kMaxPrimitives)
    terms.add("primitive count", Fidelity::not_expressible,
              "primitive ids travel as float32 pairs, exact below 2^24");
  if (scene.trace)
    terms.add("traced reflection and refraction", Fidelity::not_expressible,
              "a rasterizer does not trace secondary rays");
  if (!options.fragment_shader.empty())
    terms.add("user shader", Fidelity::approximate,
              "every object is drawn with the user's shaders: what they compute is theirs");
  classify_lights(scene, programs, terms);
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    if (material_in_use(scene, i)) classify_material(scene.materials[i], terms);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    classify_object(scene, scene.objects[i], programs[i], terms);
  if (scene.environment.kind == model::EnvironmentKind::sky)
    terms.add("sky environment", Fidelity::exact, "GLSL, the analytic function of direction");
  terms.add("near-plane clipping", Fidelity::approximate,
            "OpenGL clips in float32 clip space; new vertices and their attributes are "
            "interpolated by the driver, not by the reference's rule");
  return terms.list;
}

}  // namespace shadeproof::mesa
