// Test hook: each formula of the fast path evaluated alone, on a chosen Highway target and
// mode, so that its accuracy can be measured formula by formula against a high-precision
// evaluation. The bounds are the contracts stated in fast/src/kernels-inl.h.
#pragma once

#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/model/scene.hpp"

#include <cstddef>
#include <vector>

namespace shadeproof::fast::hooks {

enum class Formula {
  reciprocal_sqrt,         // in: x                    out: 1/√x
  reciprocal,              // in: x                    out: 1/x
  difference_of_products,  // in: a, b, c, d           out: a·b − c·d
  normalize,               // in: x, y, z              out: v/|v| (3)
  lambert,                 // in: N·L                  out: max(N·L, 0)
  pow_one_minus,           // in: δ; params: n         out: (1 − δ)ⁿ
  phong_specular,          // in: R (3), V (3); n      out: max(R·V, 0)ⁿ
  blinn_specular,          // in: N (3), H (3); n      out: max(N·H, 0)ⁿ
  beckmann_d,              // in: N·H, sin²α; m        out: D
  ggx_d,                   // in: N·H, sin²α; α        out: D
  cook_torrance_g,         // in: N·H, N·V, N·L, V·H   out: G
  fresnel_schlick,         // in: c; F0                out: F
  fresnel_exact,           // in: c; η                 out: F
  attenuation,             // in: d; k0, k1, k2, max   out: f_att
  reflect_view,            // in: N (3), V (3)         out: R_v (3)
  refract_view,            // in: N (3), V (3); η      out: T_v (3)
  barycentric_lerp,        // in: b0, b1, b2, a0, a1, a2          out: Σ bᵢ·aᵢ
  perspective_weights,     // in: q0, q1, q2, q_sum (qᵢ = bᵢ/wᵢ)  out: b′ᵢ = qᵢ/q_sum (3)
  phong_normal,            // in: b0, b1, b2, n0 (3), n1 (3), n2 (3)  out: Σbᵢnᵢ/|…| (3)
  pow_one_minus_of_four,   // in: δ (4); params: n     out: (1 − δ)ⁿ (4), the kernels'
                           // four lights at once (PowOneMinusOfEach of the mode)
};

struct FormulaInfo {
  Formula formula;
  const char* name;
  int inputs;
  int outputs;
  int params;
  // The contract, per output lane, on its stated domain. Negative: the bound depends on the
  // inputs (e.g. 3 + 2|n·log1p(−δ)| ulp for pow_one_minus): see its comment in kernels-inl.h.
  double max_ulp_accurate;
  double max_ulp_fast;
};
const std::vector<FormulaInfo>& formulas();

// Evaluates `formula` at n points: in[k][i] is input k of point i, out[k][i] output k,
// params the uniform parameters. Throws model::NotExpressible if the target is unsupported.
void evaluate(Formula formula, Target target, Mode mode, std::size_t n, const float* const* in,
              float* const* out, const float* params = nullptr);

// The fast path's vertex normals (normals.cpp, in double) of a world-space mesh: the
// lecture's n = Σnᵢ/|Σnᵢ| with the object's weighting, one per mesh vertex.
std::vector<model::Vec3> vertex_normals(const std::vector<model::Vec3>& world_positions,
                                        const model::Mesh& mesh, model::VertexWeighting weighting);

// The fast path's face normal (frame_setup.cpp, in double) of the triangle (p0, p1, p2).
model::Vec3 face_normal(const model::Vec3& p0, const model::Vec3& p1, const model::Vec3& p2);

// The fast path's shading of one point P (world space) with normal N under `scene`'s lights,
// viewer and the material of its object 0: the frame's own parameters (prepare_frame: the
// colour products in double rounded once, P − eye in double as an anchor plus offset), then
// the draw's own shading kernel (shade-inl.h ShadePoints) on every lane of one vector.
// out: R, G, B. Throws model::NotExpressible if the target is unsupported or the scene is
// not one the fast path draws.
void shade(const model::Scene& scene, Target target, Mode mode, const float P[3],
           const float N[3], float out[3]);

}  // namespace shadeproof::fast::hooks
