// Raycast rendering: primary rays through pixel centres and, with `trace`, Whitted
// reflection and refraction rays (docs/conventions.md, "Raycast visibility").
#pragma once

#include "raycast.hpp"

namespace shadeproof::reference {

template <class S>
class Tracer {
 public:
  Tracer(const SceneS<S>& sc, const RayScene<S>& rays) : sc_(sc), rays_(rays), shader_(sc) {}

  std::uint64_t texture_near_boundary() const { return shader_.texture_near_boundary(); }

  // The shaded hit of a ray; `depth` counts the rays of the path so far (primary = 1).
  ShadedPoint<S> shade_hit(const RayHit<S>& hit, const Vec3<S>& o, const Vec3<S>& d, int depth) {
    Sight<S> sight;
    sight.ray = d;
    sight.secondary = depth > 1;
    sight.environment = !sc_.scene->trace;
    ShadedPoint<S> p = hit.sphere ? shader_.sphere(hit.object, Vec3<S>(o + hit.t * d), sight)
                                  : shader_.triangle(hit.object, hit.local, hit.c, sight);
    if (sc_.scene->trace) p.color += traced_terms(hit, p, d, depth);
    return p;
  }

 private:
  // reflect·trace(R_v) + refract·trace(T_v): Snell's law with η = ior entering and 1/ior
  // leaving (the outward normal along the ray), total internal reflection giving R_v.
  Vec3<S> traced_terms(const RayHit<S>& hit, const ShadedPoint<S>& p, const Vec3<S>& d,
                       int depth) {
    Vec3<S> sum = Vec3<S>::Zero();
    const MaterialS<S>& m = *p.material;
    if (m.has_reflect)
      sum += m.reflect * radiance(p.P, formulas::normalize(reflected_view(p.N, p.V)), depth + 1,
                                  hit.id);
    if (m.has_refract) {
      const bool entering = formulas::dot(outward_normal(hit, p.P), d) < S(0);
      const S eta = entering ? m.ior : S(S(1) / m.ior);
      sum += m.refract * radiance(p.P, formulas::normalize(refracted_view(p.N, p.V, eta)),
                                  depth + 1, hit.id);
    }
    return sum;
  }

  // A secondary ray: black beyond the depth limit, env(d) when it leaves the scene.
  Vec3<S> radiance(const Vec3<S>& o, const Vec3<S>& d, int depth, std::uint32_t from) {
    if (depth > sc_.scene->max_trace_depth) return Vec3<S>::Zero();
    const std::optional<RayHit<S>> hit = rays_.nearest(o, d, from);
    if (!hit) return formulas::environment(d, sc_.scene->environment);
    return shade_hit(*hit, o, d, depth).color;
  }

  Vec3<S> outward_normal(const RayHit<S>& hit, const Vec3<S>& P) const {
    const WorldObject<S>& w = sc_.objects[hit.object];
    if (hit.sphere) return formulas::sphere_normal(P, w.center, w.radius);
    return w.face_normals[hit.local];
  }

  const SceneS<S>& sc_;
  const RayScene<S>& rays_;
  SurfaceShader<S> shader_;
};

template <class S>
void render_raycast(const SceneS<S>& sc, const Job& job, model::Image& image, JobCounts& counts) {
  const model::Scene& scene = *sc.scene;
  for (const auto& o : scene.objects) counts.triangles += o.mesh.triangles.size();
  const RayScene<S> rays(sc);
  const int W = sc.camera.width_px, H = sc.camera.height_px;
  constexpr int kRows = 4;  // rows per task
  const std::size_t tasks = static_cast<std::size_t>((H + kRows - 1) / kRows);
  std::vector<StoreCounts> task_counts(tasks);
  std::vector<std::uint64_t> task_boundary(tasks, 0);
  run_parallel(tasks, job.threads, job.progress, job.progress_from, job.progress_to,
               [&](std::size_t task) {
                 const TaskPrecision<S> precision(job.bits);
                 Tracer<S> tracer(sc, rays);
                 const int y0 = static_cast<int>(task) * kRows;
                 for (int y = y0; y < std::min(H, y0 + kRows); ++y)
                   for (int x = 0; x < W; ++x) {
                     const std::size_t i = image.index(x, y);
                     if (job.mask && !(*job.mask)[i]) continue;
                     const Vec3<S> d = formulas::normalize(primary_direction(sc.camera, x, y));
                     const std::optional<RayHit<S>> hit = rays.nearest(sc.camera.eye, d, {});
                     if (!hit) continue;
                     const std::uint64_t before = tracer.texture_near_boundary();
                     const ShadedPoint<S> p = tracer.shade_hit(*hit, sc.camera.eye, d, 1);
                     if (tracer.texture_near_boundary() != before) ++task_boundary[task];
                     // Depth: w = t·(d·forward), the distance along the view direction.
                     const S w = hit->t * formulas::dot(d, sc.camera.forward);
                     store_pixel(image, i, p.color, w, hit->id, task_counts[task]);
                   }
               });
  for (const auto& c : task_counts) {
    counts.covered += c.covered;
    counts.nonfinite += c.nonfinite;
  }
  for (const std::uint64_t b : task_boundary) counts.texture_boundary += b;
}

}  // namespace shadeproof::reference
