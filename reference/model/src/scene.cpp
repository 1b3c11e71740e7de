// The scene model's free functions (scene.hpp).
#include "shadeproof/model/scene.hpp"

namespace shadeproof::model {

std::uint32_t primitive_count(const Scene& scene) {
  std::uint32_t count = 0;
  for (const Object& object : scene.objects)
    count += object.kind == ObjectKind::sphere
                 ? 1u
                 : static_cast<std::uint32_t>(object.mesh.triangles.size());
  return count;
}

std::uint32_t first_primitive_id(const Scene& scene, std::size_t object_index) {
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < object_index && i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    id += object.kind == ObjectKind::sphere
              ? 1u
              : static_cast<std::uint32_t>(object.mesh.triangles.size());
  }
  return id;
}

bool needs_raycast(const Scene& scene) {
  if (scene.trace) return true;
  for (const Object& object : scene.objects)
    if (object.kind == ObjectKind::sphere) return true;
  return false;
}

namespace {

// Round to nearest float32 and back: the value a float32 renderer holds for x.
// Through a volatile float: GCC 12.2 at -O2 (SLP vectorisation) folds the pair of
// conversions (double)(float)x on adjacent doubles into nothing, returning x unrounded.
double f32(double x) {
  volatile float rounded = static_cast<float>(x);
  return rounded;
}

template <typename Derived>
void round_all(Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) m.coeffRef(i) = f32(m.coeff(i));
}
void round_all(std::vector<Vec3>& vectors) {
  for (Vec3& v : vectors) round_all(v);
}
void round_all(double& x) { x = f32(x); }

}  // namespace

Scene rounded_to_float32(const Scene& scene) {
  Scene s = scene;
  Camera& c = s.camera;
  round_all(c.eye);
  round_all(c.target);
  round_all(c.up);
  round_all(c.fov_y_deg);
  round_all(c.near_plane);
  round_all(c.far_plane);
  round_all(s.background);
  round_all(s.global_ambient);
  for (Light& l : s.lights) {
    round_all(l.position);
    round_all(l.direction);
    round_all(l.ambient);
    round_all(l.diffuse);
    round_all(l.specular);
    round_all(l.attenuation.k0);
    round_all(l.attenuation.k1);
    round_all(l.attenuation.k2);
  }
  for (Material& m : s.materials) {
    round_all(m.ambient);
    round_all(m.diffuse);
    round_all(m.specular);
    round_all(m.emission);
    round_all(m.shininess);
    round_all(m.cook_torrance.roughness);
    round_all(m.cook_torrance.f0);
    round_all(m.reflect);
    round_all(m.refract);
    round_all(m.ior);
    for (Color& colour : m.texture.colors) round_all(colour);
    round_all(m.texture.size);
  }
  Environment& e = s.environment;
  round_all(e.zenith);
  round_all(e.horizon);
  round_all(e.ground);
  round_all(e.checker);
  for (Object& o : s.objects) {
    round_all(o.mesh.positions);
    round_all(o.mesh.file_normals);
    round_all(o.mesh.analytic_normals);
    round_all(o.center);
    round_all(o.radius);
    round_all(o.transform);
  }
  return s;
}

}  // namespace shadeproof::model
