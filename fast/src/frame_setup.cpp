// Frame set-up: the camera basis, and per object the shading parameters (rounded to float32
// once, from products formed in double) and the world-space vertices.
#include "faults.hpp"
#include "frame.hpp"
#include "vertex_math.hpp"

#include "shadeproof/model/errors.hpp"

#include <Eigen/Geometry>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <string>

namespace shadeproof::fast::detail {
namespace {

using model::Vec3;

void store(float out[3], const Vec3& v) {
  for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(v[c]);
}

SpecKind spec_kind(const model::Material& m) {
  using model::SpecularModel;
  if (m.specular.isZero()) return SpecKind::none;  // Ks = 0: the term is not computed
  switch (m.specular_model) {
    case SpecularModel::none: return SpecKind::none;
    case SpecularModel::phong: return SpecKind::phong;
    case SpecularModel::blinn: return SpecKind::blinn;
    case SpecularModel::cook_torrance: break;
  }
  const bool ggx = m.cook_torrance.distribution == model::Distribution::ggx;
  const bool exact = m.cook_torrance.fresnel == model::FresnelForm::exact;
  if (ggx) return exact ? SpecKind::ct_ggx_exact : SpecKind::ct_ggx_schlick;
  return exact ? SpecKind::ct_beckmann_exact : SpecKind::ct_beckmann_schlick;
}

DrawLight draw_light(const model::Light& light, const model::Material& m, const Vec3& eye) {
  DrawLight out;
  out.directional = light.type == model::LightType::directional;
  const Vec3 s = out.directional ? Vec3(-light.direction.normalized()) : Vec3(light.position - eye);
  store(out.position, s);
  if (!out.directional)  // the rounding error of S − eye, so that S − P stays accurate
    for (int c = 0; c < 3; ++c) {
      out.position_lo[c] = static_cast<float>(s[c] - static_cast<double>(out.position[c]));
      out.position_exact[c] = s[c];
    }
  store(out.ambient, m.ambient.cwiseProduct(light.ambient));
  store(out.diffuse, m.diffuse.cwiseProduct(light.diffuse));
  store(out.specular, m.specular.cwiseProduct(light.specular));
  const auto& att = light.attenuation;
  if (!out.directional && att.form != model::AttenuationForm::none) {
    out.attenuated = true;
    const bool inverse_square = att.form == model::AttenuationForm::inverse_square;
    out.k0 = inverse_square ? 0.0f : static_cast<float>(att.k0);
    out.k1 = inverse_square ? 0.0f : static_cast<float>(att.k1);
    out.k2 = inverse_square ? 1.0f : static_cast<float>(att.k2);
    out.att_max = (att.clamp && !inverse_square) ? 1.0f
                                                 : std::numeric_limits<float>::infinity();
  }
  return out;
}

DrawParams draw_params(const model::Scene& scene, const model::Material& m,
                       const Vec3& forward) {
  DrawParams p;
  p.spec = scene.lights.empty() ? SpecKind::none : spec_kind(m);
  p.local_viewer = scene.viewer == model::Viewer::local;
  p.two_sided = scene.two_sided;
  p.environment = scene.environment.kind == model::EnvironmentKind::sky &&
                  (m.reflect > 0 || m.refract > 0);
  store(p.base, m.emission + m.ambient.cwiseProduct(scene.global_ambient));
  if (SHADEPROOF_FAULT(kEmissionOmitted)) store(p.base, m.ambient.cwiseProduct(scene.global_ambient));
  p.shininess = prepare_exponent(static_cast<float>(m.shininess));
  p.roughness = static_cast<float>(m.cook_torrance.roughness);
  store(p.f0, m.cook_torrance.f0);
  for (int c = 0; c < 3; ++c) {
    const double s = std::sqrt(m.cook_torrance.f0[c]);
    p.eta[c] = static_cast<float>((1 + s) / (1 - s));
  }
  p.reflect = static_cast<float>(m.reflect);
  p.refract = static_cast<float>(m.refract);
  p.ior = static_cast<float>(m.ior);
  store(p.eye, Vec3::Zero());  // shading runs in eye-relative coordinates (world_vertices)
  store(p.view_dir, -forward);
  for (const auto& light : scene.lights) p.lights.push_back(draw_light(light, m, scene.camera.eye));
  const auto& env = scene.environment;
  p.sky.present = env.kind == model::EnvironmentKind::sky;
  store(p.sky.zenith, env.zenith);
  store(p.sky.horizon, env.horizon);
  store(p.sky.ground, env.ground);
  store(p.sky.checker, env.checker);
  p.sky.cells = env.checker_cells;
  return p;
}

}  // namespace

// Declared in frame.hpp (its contract there).
model::Vec3 face_normal(const model::Vec3& p0, const model::Vec3& p1, const model::Vec3& p2) {
  return (p1 - p0).cross(p2 - p0).normalized();
}

namespace {

// The vertices as shaded are eye-relative, P − eye, formed in double and rounded once: the
// float32 shading then sees small numbers near the viewer however far the scene is from the
// origin (light positions are shifted alike in draw_light). Written in place into the
// draw's vectors (kept from frame to frame), in parallel over vertices (each one alone); the
// positions, and the vertices of given normals, by the target's SIMD kernels when there are
// (vertex_math.hpp: the same bits as its scalar formulas).
void world_vertices(Draw& draw, const Vec3& eye, const VertexKernels* kernels) {
  const model::Object& object = *draw.object;
  const model::Mesh& mesh = object.mesh;
  const std::size_t count = mesh.positions.size();
  draw.positions.resize(count);
  const AffineRows affine = affine_rows(object.transform);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      if (kernels != nullptr) {
                        kernels->world_positions(affine, mesh.positions.data() + r.begin(),
                                                 r.size(), draw.positions.data() + r.begin());
                        return;
                      }
                      for (std::size_t v = r.begin(); v != r.end(); ++v)
                        draw.positions[v] = world_position(affine, mesh.positions[v]);
                    });
  auto pos = [&](std::size_t v) { return Vec3(draw.positions[v] - eye); };

  if (draw.shading == model::Shading::flat) {
    // Flat: lit once per triangle at p0 with the face normal.
    draw.vertices.clear();
    for (const auto& t : mesh.triangles)
      draw.vertices.push_back({pos(t[0]), face_normal(pos(t[0]), pos(t[1]), pos(t[2]))});
    return;
  }
  if (object.normals == model::NormalSource::face) {
    draw.per_corner = true;
    draw.vertices.clear();
    for (const auto& t : mesh.triangles) {
      const Vec3 n = face_normal(pos(t[0]), pos(t[1]), pos(t[2]));
      for (int c = 0; c < 3; ++c) draw.vertices.push_back({pos(t[c]), n});
    }
    return;
  }
  const std::vector<Vec3>* given = nullptr;
  if (object.normals == model::NormalSource::file && !mesh.file_normals.empty())
    given = &mesh.file_normals;
  else if (object.normals == model::NormalSource::analytic && !mesh.analytic_normals.empty())
    given = &mesh.analytic_normals;
  // Resized, not cleared: a frame of the same mesh constructs (zeroes) nothing; every vertex
  // is written below.
  draw.vertices.resize(count);
  if (given != nullptr) {
    // By the inverse transpose of the transform's upper 3×3, renormalised.
    const LinearRows linear =
        linear_rows(object.transform.topLeftCorner<3, 3>().inverse().transpose());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        if (kernels != nullptr) {
                          kernels->world_vertices(linear, eye, draw.positions.data() + r.begin(),
                                                  given->data() + r.begin(), r.size(),
                                                  draw.vertices.data() + r.begin());
                          return;
                        }
                        for (std::size_t v = r.begin(); v != r.end(); ++v)
                          draw.vertices[v] = {pos(v), unit_normal(linear, (*given)[v])};
                      });
    return;
  }
  std::vector<Vec3> eye_relative(count);
  for (std::size_t v = 0; v < count; ++v) eye_relative[v] = pos(v);
  const std::vector<Vec3> normals = vertex_normals(eye_relative, mesh, object.vertex_weighting);
  for (std::size_t v = 0; v < count; ++v) draw.vertices[v] = {eye_relative[v], normals[v]};
}

}  // namespace

Frame prepare_frame(const model::Scene& scene, Mode mode, const VertexKernels* vertices) {
  Frame f;
  prepare_frame(scene, mode, f, vertices);
  return f;
}

void prepare_frame(const model::Scene& scene, Mode mode, Frame& f,
                   const VertexKernels* vertices) {
  if (scene.trace)
    throw model::NotExpressible(scene.path + ": the fast rasterizer cannot trace reflection "
                                "or refraction (scene sets `trace`)");
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].kind == model::ObjectKind::sphere)
      throw model::NotExpressible(scene.path + ": /objects/" + std::to_string(i) +
                                  ": the fast rasterizer cannot draw an analytic sphere");
  for (const model::Material& m : scene.materials)
    if (m.texture.kind != model::TextureKind::none) {
      std::string token;  // the name as a JSON pointer token (RFC 6901: ~ → ~0, / → ~1)
      for (const char c : m.name) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      throw model::NotExpressible(scene.path + ": /materials/" + token + "/texture: material '" +
                                  m.name + "': the fast rasterizer has no checker texture");
    }
  const auto& cam = scene.camera;
  f.width = cam.width;
  f.height = cam.height;
  f.near_plane = static_cast<float>(cam.near_plane);
  f.far_plane = static_cast<float>(cam.far_plane);
  f.clip_near = cam.near_plane;
  store(f.background, scene.background);
  f.eye = cam.eye;
  f.forward = (cam.target - cam.eye).normalized();
  f.right = f.forward.cross(cam.up).normalized();
  f.up = f.right.cross(f.forward);
  f.tan_half_fov = std::tan(cam.fov_y_deg * (M_PI / 360.0));
  f.aspect = static_cast<double>(cam.width) / cam.height;
  f.accurate = mode == Mode::accurate;

  f.counters = {};
  f.draws.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const model::Object& object = scene.objects[i];
    Draw& draw = f.draws[i];
    draw.object = &object;
    draw.per_corner = false;
    draw.colours_finite = false;  // until LightVertices has checked them
    draw.shading = object.shading;
    draw.screen_interpolation = object.interpolation == model::Interpolation::screen;
    draw.first_id = model::first_primitive_id(scene, i);
    draw.params = draw_params(scene, scene.materials.at(object.material), f.forward);
    draw.key = {draw.params.spec, draw.params.local_viewer, draw.params.environment,
                f.accurate, false};
    world_vertices(draw, cam.eye, vertices);
  }
}

const char* spec_kind_name(SpecKind kind) {
  switch (kind) {
    case SpecKind::none: return "diffuse";
    case SpecKind::phong: return "phong";
    case SpecKind::blinn: return "blinn";
    case SpecKind::ct_beckmann_schlick: return "ct-beckmann-schlick";
    case SpecKind::ct_beckmann_exact: return "ct-beckmann-exact";
    case SpecKind::ct_ggx_schlick: return "ct-ggx-schlick";
    case SpecKind::ct_ggx_exact: return "ct-ggx-exact";
  }
  return "?";
}

std::string kernel_name(const KernelKey& key) {
  if (key.generic) return std::string("generic/") + (key.accurate ? "accurate" : "fast");
  std::string name = spec_kind_name(key.spec);
  name += key.local_viewer ? "/local" : "/infinite";
  if (key.environment) name += "/env";
  name += key.accurate ? "/accurate" : "/fast";
  return name;
}

}  // namespace shadeproof::fast::detail
