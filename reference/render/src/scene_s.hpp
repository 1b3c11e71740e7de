// The scene converted once to the scalar S: camera, lights, materials and world geometry.
// Every double enters exactly (formulas::from_double); nothing is rounded on the way in.
#pragma once

#include "camera.hpp"
#include "texture.hpp"
#include "world.hpp"

#include "shadeproof/formulas/illumination.hpp"
#include "shadeproof/formulas/scalar.hpp"
#include "shadeproof/model/scene.hpp"

#include <cstdint>
#include <vector>

namespace shadeproof::reference {

template <class S>
struct LightS {
  model::LightType type = model::LightType::point;
  Vec3<S> position;    // point lights: S
  Vec3<S> toward;      // directional lights: L = −direction
  Vec3<S> Ia, Id, Is;  // Ia,i, Id,i, Is,i
  model::Attenuation attenuation;
};

template <class S>
struct MaterialS {
  formulas::MaterialTerms<S> terms;
  S reflect, refract, ior;
  bool has_reflect = false, has_refract = false;
  TextureS<S> texture;  // kind none: `terms` as they are
};

template <class S>
struct SceneS {
  const model::Scene* scene = nullptr;
  CameraS<S> camera;
  Vec3<S> Ia_global;
  std::vector<LightS<S>> lights;
  std::vector<MaterialS<S>> materials;
  std::vector<WorldObject<S>> objects;
  std::vector<std::uint32_t> first_id;  // first primitive id of each object
};

template <class S>
MaterialS<S> make_material(const model::Material& m) {
  using formulas::from_double;
  MaterialS<S> out;
  out.terms.Ka = from_double<S>(m.ambient);
  out.terms.Kd = from_double<S>(m.diffuse);
  out.terms.Ks = from_double<S>(m.specular);
  out.terms.E = from_double<S>(m.emission);
  out.terms.shininess = from_double<S>(m.shininess);
  out.terms.model = m.specular_model;
  out.terms.ct.roughness = from_double<S>(m.cook_torrance.roughness);
  out.terms.ct.distribution = m.cook_torrance.distribution;
  out.terms.ct.fresnel = m.cook_torrance.fresnel;
  out.terms.ct.f0 = from_double<S>(m.cook_torrance.f0);
  out.reflect = from_double<S>(m.reflect);
  out.refract = from_double<S>(m.refract);
  out.ior = from_double<S>(m.ior);
  out.has_reflect = m.reflect != 0.0;
  out.has_refract = m.refract != 0.0;
  out.texture = make_texture<S>(m.texture);
  return out;
}

template <class S>
LightS<S> make_light(const model::Light& l) {
  using formulas::from_double;
  LightS<S> out;
  out.type = l.type;
  out.position = from_double<S>(l.position);
  out.toward = Vec3<S>(-from_double<S>(l.direction));
  out.Ia = from_double<S>(l.ambient);
  out.Id = from_double<S>(l.diffuse);
  out.Is = from_double<S>(l.specular);
  out.attenuation = l.attenuation;
  return out;
}

// Builds everything in the calling thread, which must hold the precision guard for S.
template <class S>
SceneS<S> make_scene(const model::Scene& scene) {
  SceneS<S> out;
  out.scene = &scene;
  out.camera = make_camera<S>(scene.camera);
  out.Ia_global = formulas::from_double<S>(scene.global_ambient);
  for (const auto& l : scene.lights) out.lights.push_back(make_light<S>(l));
  for (const auto& m : scene.materials) out.materials.push_back(make_material<S>(m));
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    out.objects.push_back(make_world_object<S>(scene.objects[i]));
    out.first_id.push_back(model::first_primitive_id(scene, i));
  }
  return out;
}

}  // namespace shadeproof::reference
