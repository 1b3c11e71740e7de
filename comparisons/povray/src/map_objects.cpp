// Objects, shading and normals in POV-Ray's terms.
//
// POV-Ray shades every visible point with the normal it finds there: per-pixel lighting
// (our `phong` shading). A mesh2 triangle with normal_vectors interpolates them by the hit
// point's barycentrics and renormalises (each given normal is normalised first); a triangle
// whose three normals are equal is made flat and takes its face normal instead
// (povray_facts_test: Mesh2TriangleWithEqualNormalsIsFlat).
#include "map_parts.hpp"
#include "shadeproof/model/world_mesh.hpp"

#include <cmath>

namespace shadeproof::povray::detail {
namespace {

// POV-Ray stores normals as float: equal after rounding means flat to it.
bool equal_as_float(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (static_cast<float>(a[k]) != static_cast<float>(b[k])) return false;
  return true;
}

bool lit_by_point_light(const model::Scene& scene) {
  for (const auto& light : scene.lights)
    if (light.type == model::LightType::point) return true;
  return false;
}

}  // namespace

void map_objects(const model::Scene& scene, Mapping& mapping) {
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const model::Object& object = scene.objects[o];
    const std::string name = "object " + std::to_string(o) + " (" + object.name + ")";
    auto term = [&](std::string what, Fidelity f, std::string why) {
      mapping.terms.push_back({what + " of " + name, f, std::move(why)});
    };
    if (object.kind == model::ObjectKind::sphere) {
      term("analytic sphere, normal (p−c)/r", Fidelity::exact, "sphere { center, radius }");
      continue;
    }
    const auto m = static_cast<std::size_t>(object.material);
    const bool lit = material_lit(scene, m);
    if (object.shading != model::Shading::phong &&
        scene.materials[m].texture.kind != model::TextureKind::none) {
      term("texture under flat or Gouraud shading", Fidelity::not_expressible,
           "our texture is evaluated where the lighting is (p0, or the vertices); POV-Ray "
           "evaluates the pigment at every visible point");
    }
    switch (object.shading) {
      case model::Shading::flat:
        if (lit && (lit_by_point_light(scene) || material_specular(scene.materials[m]))) {
          term("flat constant-colour shading", Fidelity::not_expressible,
               "lit once at p0 for the whole face; POV-Ray lights every point (L, V vary)");
        } else {
          term("flat shading", Fidelity::exact,
               "directional lights and no highlight: the colour is constant over each face");
        }
        break;
      case model::Shading::gouraud:
        if (lit) {
          term("Gouraud shading", Fidelity::not_expressible,
               "colours interpolated from the vertices; POV-Ray lights every point");
        } else {
          term("Gouraud shading", Fidelity::exact, "unlit material: constant colour");
        }
        break;
      case model::Shading::phong:
        if (object.interpolation == model::Interpolation::screen) {
          term("screen-space interpolation", Fidelity::approximate,
               "POV-Ray interpolates normals by the hit point's 3D barycentrics "
               "(perspective-correct)");
        }
        break;
    }
    if (object.normals == model::NormalSource::face || object.shading != model::Shading::phong) {
      term("face normals", Fidelity::exact, "mesh2 without normal_vectors");
    } else {
      const model::WorldMesh world = model::world_mesh(object);
      std::size_t flat_mismatch = 0;
      for (std::size_t t = 0; t < world.triangles.size(); ++t) {
        const auto& n = world.corner_normals[t];
        if (!equal_as_float(n[0], n[1]) || !equal_as_float(n[0], n[2])) continue;
        const auto& tri = world.triangles[t];
        const Vec3 f = model::face_normal(world.positions[tri[0]], world.positions[tri[1]],
                                   world.positions[tri[2]]);
        if (std::abs(f.dot(n[0])) < 1.0 - 1e-12) ++flat_mismatch;
      }
      if (flat_mismatch > 0) {
        term("vertex normals", Fidelity::not_expressible,
             std::to_string(flat_mismatch) +
                 " triangles have three equal normals unlike their face normal; POV-Ray "
                 "makes such a triangle flat");
      } else {
        term("interpolated vertex normals", Fidelity::exact,
             "mesh2 normal_vectors, interpolated by barycentrics and renormalised");
      }
    }
    if (object.cull != model::Cull::none) {
      term("back/front-face culling", Fidelity::approximate,
           "POV-Ray has no culling: equal only where culled faces are hidden anyway "
           "(closed meshes seen from outside)");
    }
  }
}

}  // namespace shadeproof::povray::detail
