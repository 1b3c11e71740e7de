// A tiny scene every exporter and classification test starts from: one triangle, one point
// light with 1/(k0 + k1·d), one Blinn material, two-sided, 4×2 pixels.
#pragma once

#include "shadeproof/model/scene.hpp"

namespace shadeproof::povray::test {

inline model::Scene tiny_scene() {
  model::Scene s;
  s.name = "tiny";
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_deg = 90;
  s.camera.width = 4;
  s.camera.height = 2;
  s.background = {0, 0, 0};
  s.global_ambient = {0.5, 0.5, 0.5};
  s.two_sided = true;
  model::Light light;
  light.position = {1, 2, 3};
  light.diffuse = {1, 1, 1};
  light.specular = {1, 1, 1};
  light.attenuation.form = model::AttenuationForm::polynomial;
  light.attenuation.k0 = 1;
  light.attenuation.k1 = 0.5;
  light.attenuation.k2 = 0;
  s.lights.push_back(light);
  model::Material m;
  m.name = "plastic";
  m.ambient = {0.25, 0.5, 0};
  m.diffuse = {0.5, 0.25, 0};
  m.specular = {0.5, 0.5, 0.5};
  m.shininess = 4;
  m.specular_model = model::SpecularModel::blinn;
  s.materials.push_back(m);
  model::Object o;
  o.name = "triangle";
  o.source = "obj:triangle.obj";
  o.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  o.mesh.triangles = {{0, 1, 2}};
  o.shading = model::Shading::phong;
  o.normals = model::NormalSource::face;
  o.cull = model::Cull::none;
  s.objects.push_back(o);
  return s;
}

}  // namespace shadeproof::povray::test
