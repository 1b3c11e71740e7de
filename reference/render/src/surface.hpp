// Shading a visible point of a triangle or sphere per the object's shading mode
// (docs/conventions.md, "Shading"): flat lit once at p0 with the face normal, Gouraud lit at
// the three vertices and the colours interpolated, Phong lit per point with the interpolated,
// renormalised normal. Raster points take the two_sided rule; raycast points turn their
// normal to face the ray (N·d < 0).
#pragma once

#include "shade.hpp"

#include <array>
#include <cstdint>
#include <optional>

namespace shadeproof::reference {

// A shaded point: its colour, and the vectors a traced ray continues from.
template <class S>
struct ShadedPoint {
  Vec3<S> color;
  Vec3<S> P, N, V;
  const MaterialS<S>* material = nullptr;
};

// How a point is seen. Raster: `ray` empty, the viewer of the conventions. Raycast: the ray's
// unit direction d; `secondary` rays see with V = −d instead of the camera's viewer.
template <class S>
struct Sight {
  std::optional<Vec3<S>> ray;
  bool secondary = false;
  bool environment = true;  // false when tracing replaces the environment terms
  // Raster with screen interpolation: the pixel's perspective-correct barycentrics, where a
  // texture is evaluated (the surface point the pixel sees; lighting uses the screen ones).
  const std::array<S, 3>* texture_c = nullptr;
};

template <class S>
class SurfaceShader {
 public:
  explicit SurfaceShader(const SceneS<S>& sc) : sc_(sc) {}

  // Texture evaluations so far whose point lay within kCheckerAmbiguity of a checker cell
  // boundary (another renderer may pick the other cell there).
  std::uint64_t texture_near_boundary() const { return near_boundary_; }

  // Triangle `local` of object `object` at the original triangle's barycentrics c.
  ShadedPoint<S> triangle(std::size_t object, std::size_t local, const std::array<S, 3>& c,
                          const Sight<S>& sight) {
    const model::Object& obj = sc_.scene->objects[object];
    const WorldObject<S>& w = sc_.objects[object];
    const auto& tri = obj.mesh.triangles[local];
    const MaterialS<S>& m = sc_.materials[static_cast<std::size_t>(obj.material)];
    const Vec3<S>& face = w.face_normals[local];
    // Raycast: the ray sees the back of the face when the face normal points along it.
    const bool back = sight.ray && formulas::dot(face, *sight.ray) > S(0);
    ShadedPoint<S> out;
    out.material = &m;
    out.P = formulas::barycentric_affine(c[0], c[1], c[2], w.positions[tri[0]],
                                         w.positions[tri[1]], w.positions[tri[2]]);
    switch (obj.shading) {
      case model::Shading::flat: {
        Corners* cached = cached_corners(object, local, back, sight);
        if (cached != nullptr && cached->ready) {
          out.color = cached->I[0];
        } else {
          const Vec3<S>& p0 = w.positions[tri[0]];
          const Vec3<S> V = view_at(p0, sight);
          const Vec3<S> N = facing(face, V, sight);
          out.color = lit(m, p0, N, V, sight);
          if (cached != nullptr) {
            cached->I[0] = out.color;
            cached->ready = true;
          }
        }
        out.N = facing(face, view_at(out.P, sight), sight);
        break;
      }
      case model::Shading::gouraud: {
        Corners* cached = cached_corners(object, local, back, sight);
        Corners fresh;
        Corners& corners = cached != nullptr ? *cached : fresh;
        if (!corners.ready) {
          for (int k = 0; k < 3; ++k) {
            const Vec3<S>& pk = w.positions[tri[k]];
            const Vec3<S> V = view_at(pk, sight);
            Vec3<S> N = corner_normal(w, tri, local, k);
            if (sight.ray) {
              if (back) N = -N;
            } else {
              N = two_sided_normal(sc_, N, V);
            }
            corners.I[k] = lit(m, pk, N, V, sight);
          }
          corners.ready = true;
        }
        const std::array<Vec3<S>, 3>& I = corners.I;
        out.color = formulas::barycentric_affine(c[0], c[1], c[2], I[0], I[1], I[2]);
        out.N = facing(interpolated_normal(w, tri, local, c), view_at(out.P, sight), sight);
        break;
      }
      case model::Shading::phong: {
        const Vec3<S> V = view_at(out.P, sight);
        out.N = facing(interpolated_normal(w, tri, local, c), V, sight);
        if (sight.texture_c != nullptr) {
          const std::array<S, 3>& t = *sight.texture_c;
          const Vec3<S> textured = formulas::barycentric_affine(
              t[0], t[1], t[2], w.positions[tri[0]], w.positions[tri[1]], w.positions[tri[2]]);
          out.color = lit(m, out.P, out.N, V, sight, &textured);
        } else {
          out.color = lit(m, out.P, out.N, V, sight);
        }
        break;
      }
    }
    out.V = view_at(out.P, sight);
    return out;
  }

  // An analytic sphere at its hit point P: N = (P − c)/r, lit per point.
  ShadedPoint<S> sphere(std::size_t object, const Vec3<S>& P, const Sight<S>& sight) {
    const model::Object& obj = sc_.scene->objects[object];
    const WorldObject<S>& w = sc_.objects[object];
    ShadedPoint<S> out;
    out.material = &sc_.materials[static_cast<std::size_t>(obj.material)];
    out.P = P;
    out.V = view_at(P, sight);
    out.N = facing(formulas::sphere_normal(P, w.center, w.radius), out.V, sight);
    out.color = lit(*out.material, P, out.N, out.V, sight);
    return out;
  }

 private:
  // Colours lit at a triangle's vertices (flat: I[0] at p0), kept for the next pixels of the
  // same triangle. They depend only on the triangle and the side it is seen from, so reuse
  // gives the same bits as recomputing. Secondary rays see with V = −d and are not cached.
  struct Corners {
    std::uint64_t key = ~std::uint64_t{0};
    bool ready = false;
    std::array<Vec3<S>, 3> I;
  };
  static constexpr std::size_t kCacheSize = 64;

  Corners* cached_corners(std::size_t object, std::size_t local, bool back,
                          const Sight<S>& sight) {
    if (sight.secondary) return nullptr;
    const std::uint64_t key = (static_cast<std::uint64_t>(object) << 40) ^
                              (static_cast<std::uint64_t>(local) << 1) ^ (back ? 1u : 0u);
    if (cache_.empty()) cache_.resize(kCacheSize);
    Corners& slot = cache_[static_cast<std::size_t>(key % kCacheSize)];
    if (slot.key != key) {
      slot.key = key;
      slot.ready = false;
    }
    return &slot;
  }

  Vec3<S> view_at(const Vec3<S>& P, const Sight<S>& sight) const {
    if (sight.secondary) return Vec3<S>(-*sight.ray);
    return view_vector(sc_, P);
  }

  // Raster: the two_sided rule against V. Raycast: N turned to face the ray.
  Vec3<S> facing(const Vec3<S>& N, const Vec3<S>& V, const Sight<S>& sight) const {
    if (sight.ray) return formulas::dot(N, *sight.ray) > S(0) ? Vec3<S>(-N) : N;
    return two_sided_normal(sc_, N, V);
  }

  // Phong's normal: Σcᵢnᵢ renormalised; `face` normals are the face normal itself.
  Vec3<S> interpolated_normal(const WorldObject<S>& w, const std::array<std::uint32_t, 3>& tri,
                              std::size_t local, const std::array<S, 3>& c) const {
    if (w.normals.empty()) return w.face_normals[local];
    return formulas::phong_normal(c[0], c[1], c[2], w.normals[tri[0]], w.normals[tri[1]],
                                  w.normals[tri[2]]);
  }

  // The lighting equation at P; a texture is evaluated at `texture_at` (default P).
  Vec3<S> lit(const MaterialS<S>& m, const Vec3<S>& P, const Vec3<S>& N, const Vec3<S>& V,
              const Sight<S>& sight, const Vec3<S>* texture_at = nullptr) {
    Vec3<S> I;
    if (m.texture.kind == model::TextureKind::none) {
      I = direct_at(sc_, m.terms, P, N, V, scratch_);
    } else {
      bool near_boundary = false;
      const Vec3<S>& Pt = texture_at != nullptr ? *texture_at : P;
      I = direct_at(sc_, textured_terms(m.terms, m.texture, Pt, near_boundary), P, N, V, scratch_);
      if (near_boundary) ++near_boundary_;
    }
    if (sight.environment) I += environment_terms(sc_, m, N, V);
    return I;
  }

  const SceneS<S>& sc_;
  std::uint64_t near_boundary_ = 0;
  std::vector<formulas::LightAtPoint<S>> scratch_;
  std::vector<Corners> cache_;
};

}  // namespace shadeproof::reference
