// map_scene: camera, sidedness, environment, and the parts (lights, materials, objects).
#include "map_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <limits>

namespace shadeproof::povray::detail {

bool material_used(const model::Scene& scene, std::size_t m) {
  for (const auto& object : scene.objects)
    if (static_cast<std::size_t>(object.material) == m) return true;
  return false;
}

bool material_lit(const model::Scene& scene, std::size_t m) {
  const model::Material& mat = scene.materials[m];
  return !scene.lights.empty() && (!mat.diffuse.isZero(0.0) || material_specular(mat));
}

namespace {

bool refracted_rays(const model::Scene& scene) {
  if (!scene.trace) return false;
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    if (material_used(scene, m) && scene.materials[m].refract > 0) return true;
  return false;
}

bool secondary_rays(const model::Scene& scene) {
  if (!scene.trace) return false;
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const auto& mat = scene.materials[m];
    if (material_used(scene, m) && (mat.reflect > 0 || mat.refract > 0)) return true;
  }
  return false;
}

// Centre and radius of a sphere holding the eye and every object.
void scene_bounds(const model::Scene& scene, Vec3& center, double& radius) {
  Vec3 lo = scene.camera.eye, hi = scene.camera.eye;
  auto grow = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& object : scene.objects) {
    if (object.kind == model::ObjectKind::sphere) {
      grow(object.center - Vec3::Constant(object.radius));
      grow(object.center + Vec3::Constant(object.radius));
      continue;
    }
    const Eigen::Matrix3d linear = object.transform.topLeftCorner<3, 3>();
    const Vec3 offset = object.transform.topRightCorner<3, 1>();
    for (const Vec3& p : object.mesh.positions) grow(linear * p + offset);
  }
  center = (lo + hi) / 2;
  radius = (hi - lo).norm() / 2;
}

}  // namespace

// Secondary rays that leave the scene take env(d) (0 for `none`) in our model but POV-Ray's
// background: an enclosing sphere marked no_image (invisible to camera rays, so primary
// misses still show the background) carries env as a pigment of the direction from its
// centre. For a ray from a point at distance s from the centre the direction differs from the
// ray's by at most s/R: with R = 10^6 (POV-Ray ignores hits beyond 10^7) that is 10^-6 per
// unit of scene size. A constant environment (`none`: 0) is exact.
void map_environment(const model::Scene& scene, Mapping& mapping) {
  mapping.terms.push_back({"background colour", Fidelity::exact, "background { rgb }"});
  if (!secondary_rays(scene)) return;
  double extent = 0;
  scene_bounds(scene, mapping.environment_center, extent);
  mapping.environment_sphere = true;
  mapping.environment_radius = 1e6;
  if (scene.environment.kind == model::EnvironmentKind::none) {
    mapping.terms.push_back({"environment none (env = 0 for secondary rays)", Fidelity::exact,
                             "black no_image sphere around the scene; refracted rays, which "
                             "do not see it, reach the transparent background (0)"});
  } else if (refracted_rays(scene)) {
    // PovrayFacts.NoImageObjectsAreInvisibleThroughTransmittingSurfaces: a transmitted ray
    // leaving the scene reaches the background (transparent: 0), never the no_image sphere.
    mapping.terms.push_back({"sky environment seen by refracted rays", Fidelity::not_expressible,
                             "POV-Ray's transmitted rays do not see no_image objects, so the "
                             "enclosing environment sphere cannot be seen through glass"});
  } else if (extent > 1e3) {
    mapping.terms.push_back({"sky environment", Fidelity::not_expressible,
                             "scene larger than 10^3: the enclosing sphere's direction error "
                             "s/R exceeds 10^-3"});
  } else {
    mapping.terms.push_back(
        {"sky environment", Fidelity::approximate,
         "pigment of the direction from the centre of a no_image sphere of radius 10^6: "
         "direction error ≤ " + std::to_string(std::max(extent, 1e-6) / 1e6) +
             "; checker cells flip only that close to their edges"});
  }
}

namespace {

std::string degrees_text(double degrees) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", degrees);
  return buffer;
}

}  // namespace

double camera_direction_length(const model::Camera& camera) {
  const double half_angle = camera.fov_y_deg * (std::numbers::pi / 180.0) / 2;
  return 1.0 / (2.0 * std::tan(half_angle));
}

Mapping map_scene(const model::Scene& scene) {
  Mapping mapping;
  mapping.direction_length = camera_direction_length(scene.camera);
  if (!(mapping.direction_length <= kMaxDirectionLength)) {
    mapping.terms.push_back({"camera (pixel-centre rays)", Fidelity::not_expressible,
                             "fov_y " + degrees_text(scene.camera.fov_y_deg) +
                                 "° makes POV-Ray's direction longer than 1e12 (fov_y below "
                                 "about 1e-10°)"});
    mapping.direction_length = 1;
  } else {
    mapping.terms.push_back({"camera (pixel-centre rays)", Fidelity::exact,
                             "right <−W/H,0,0>, up <0,1,0>, direction <0,0,1/(2·tan(fov_y/2))>, "
                             "sky up, look_at target: the same ray per pixel centre"});
  }
  mapping.terms.push_back({"near and far planes", Fidelity::exact,
                           "POV-Ray has none; nor has the reference's raycast visibility, the "
                           "one POV-Ray is compared with (geometry crossing them is seen alike)"});
  if (!scene.two_sided) {
    mapping.terms.push_back({"one-sided lighting", Fidelity::approximate,
                             "POV-Ray turns every normal toward the ray: equal wherever the "
                             "visible side's normal faces the viewer"});
  }
  map_lights(scene, mapping);
  map_materials(scene, mapping);
  map_objects(scene, mapping);
  map_environment(scene, mapping);
  return mapping;
}

}  // namespace shadeproof::povray::detail
