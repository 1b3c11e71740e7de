// Raycast visibility (docs/conventions.md, "Raycast visibility"): rays through pixel centres,
// the nearest hit (t > 0, then the lower primitive id) of every triangle and analytic sphere,
// intersections solved in S, and with `trace` Whitted reflection and refraction rays.
#pragma once

#include "bvh.hpp"
#include "job.hpp"
#include "parallel.hpp"
#include "store.hpp"
#include "surface.hpp"

#include <limits>
#include <optional>
#include <vector>

namespace shadeproof::reference {

template <class S>
struct RayHit {
  S t;
  std::uint32_t id = 0;
  std::uint32_t object = 0, local = 0;
  bool sphere = false;
  std::array<S, 3> c;  // triangle: barycentrics of the hit point
};

// Möller–Trumbore: o + t·d = (1 − u − v)·p0 + u·p1 + v·p2, solved by Cramer's rule in S.
// Hit when u ≥ 0, v ≥ 0, u + v ≤ 1 and t > 0; the barycentrics are (1 − u − v, u, v).
template <class S>
bool intersect_triangle(const Vec3<S>& o, const Vec3<S>& d, const Vec3<S>& p0,
                        const Vec3<S>& p1, const Vec3<S>& p2, S& t, std::array<S, 3>& c) {
  const Vec3<S> e1 = p1 - p0, e2 = p2 - p0;
  const Vec3<S> pvec = formulas::cross(d, e2);
  const S det = formulas::dot(e1, pvec);
  if (det == S(0)) return false;
  const Vec3<S> s = o - p0;
  const S u = formulas::dot(s, pvec) / det;
  if (u < S(0) || u > S(1)) return false;
  const Vec3<S> qvec = formulas::cross(s, e1);
  const S v = formulas::dot(d, qvec) / det;
  if (v < S(0) || u + v > S(1)) return false;
  t = formulas::dot(e2, qvec) / det;
  if (!(t > S(0))) return false;
  c = {S(S(1) - u - v), u, v};
  return true;
}

// |o + t·d − c|² = r² with d unit: t = −b ± √(b² − (|o − c|² − r²)), b = d·(o − c); the
// nearest t > 0. A ray leaving the sphere's own surface (`from_surface`) takes the other root
// t = −2b, so it never re-hits its own origin.
template <class S>
bool intersect_sphere(const Vec3<S>& o, const Vec3<S>& d, const Vec3<S>& center,
                      const S& radius, bool from_surface, S& t) {
  using std::sqrt;
  const Vec3<S> oc = o - center;
  const S b = formulas::dot(d, oc);
  if (from_surface) {
    t = S(-2) * b;
    return t > S(0);
  }
  const S disc = b * b - (formulas::dot(oc, oc) - radius * radius);
  if (disc < S(0)) return false;
  const S root = sqrt(disc);
  const S near_t = -b - root, far_t = -b + root;
  if (near_t > S(0)) {
    t = near_t;
    return true;
  }
  if (far_t > S(0)) {
    t = far_t;
    return true;
  }
  return false;
}

template <class S>
class RayScene {
 public:
  explicit RayScene(const SceneS<S>& sc) : sc_(sc), bvh_(boxes(sc)) {}

  // The nearest hit of the ray o + t·d (d unit); `from` is the primitive the ray leaves (a
  // triangle is skipped, a sphere takes its far root), or none for primary rays.
  std::optional<RayHit<S>> nearest(const Vec3<S>& o, const Vec3<S>& d,
                                   std::optional<std::uint32_t> from) const {
    std::optional<RayHit<S>> best;
    const std::array<double, 3> od{static_cast<double>(o[0]), static_cast<double>(o[1]),
                                   static_cast<double>(o[2])};
    const std::array<double, 3> dd{static_cast<double>(d[0]), static_cast<double>(d[1]),
                                   static_cast<double>(d[2])};
    bvh_.candidates(
        od, dd,
        [&] { return best ? static_cast<double>(best->t) : std::numeric_limits<double>::infinity(); },
        [&](std::uint32_t k) {
          const Prim& p = prims_[k];
          const bool is_from = from && *from == p.id;
          RayHit<S> h;
          h.id = p.id;
          h.object = p.object;
          h.local = p.local;
          h.sphere = p.sphere;
          if (p.sphere) {
            const WorldObject<S>& w = sc_.objects[p.object];
            if (!intersect_sphere(o, d, w.center, w.radius, is_from, h.t)) return;
          } else {
            if (is_from) return;
            const WorldObject<S>& w = sc_.objects[p.object];
            const auto& tri = sc_.scene->objects[p.object].mesh.triangles[p.local];
            if (!intersect_triangle(o, d, w.positions[tri[0]], w.positions[tri[1]],
                                    w.positions[tri[2]], h.t, h.c))
              return;
          }
          if (!best || h.t < best->t || (h.t == best->t && h.id < best->id)) best = std::move(h);
        });
    return best;
  }

 private:
  struct Prim {
    std::uint32_t id, object, local;
    bool sphere;
  };

  std::vector<Box> boxes(const SceneS<S>& sc) {
    std::vector<Box> out;
    auto to_d = [](const Vec3<S>& p) {
      return std::array<double, 3>{static_cast<double>(p[0]), static_cast<double>(p[1]),
                                   static_cast<double>(p[2])};
    };
    for (std::size_t o = 0; o < sc.scene->objects.size(); ++o) {
      const model::Object& obj = sc.scene->objects[o];
      const WorldObject<S>& w = sc.objects[o];
      if (obj.kind == model::ObjectKind::sphere) {
        Box b;
        const S r = w.radius;
        b.extend(to_d(Vec3<S>(w.center - Vec3<S>(r, r, r))));
        b.extend(to_d(Vec3<S>(w.center + Vec3<S>(r, r, r))));
        b.widen();
        out.push_back(b);
        prims_.push_back({sc.first_id[o], static_cast<std::uint32_t>(o), 0, true});
        continue;
      }
      for (std::size_t i = 0; i < obj.mesh.triangles.size(); ++i) {
        Box b;
        for (int k = 0; k < 3; ++k) b.extend(to_d(w.positions[obj.mesh.triangles[i][k]]));
        b.widen();
        out.push_back(b);
        prims_.push_back({sc.first_id[o] + static_cast<std::uint32_t>(i),
                          static_cast<std::uint32_t>(o), static_cast<std::uint32_t>(i), false});
      }
    }
    return out;
  }

  const SceneS<S>& sc_;
  std::vector<Prim> prims_;  // filled by boxes() before bvh_ is built
  Bvh bvh_;
};

}  // namespace shadeproof::reference
