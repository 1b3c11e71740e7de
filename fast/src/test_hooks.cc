// The formula test hook (shadeproof/fast/test_hooks.hpp): every target evaluates each
// formula of kernels-inl.h on padded SoA copies of the inputs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "test_hooks.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "kernels-inl.h"
#include "shadeproof/fast/test_hooks.hpp"

#include <algorithm>
#include <vector>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {

template <bool kA>
void EvaluateMode(hooks::Formula f, std::size_t n, const float* const* in, float* const* out,
                  const float* p) {
  using D = hn::ScalableTag<float>;
  const D d;
  using hooks::Formula;
  const detail::Exponent n_ = detail::prepare_exponent(p[0]);  // for the powers
  for (std::size_t i = 0; i < n; i += hn::Lanes(d)) {
    auto at = [&](int k) { return hn::LoadU(d, in[k] + i); };
    auto v3 = [&](int k) { return V3<D>{at(k), at(k + 1), at(k + 2)}; };
    auto put = [&](int k, VF<D> v) { hn::StoreU(v, d, out[k] + i); };
    auto put3 = [&](const V3<D>& v) { put(0, v.x), put(1, v.y), put(2, v.z); };
    switch (f) {
      case Formula::reciprocal_sqrt: put(0, ReciprocalSqrt<kA>(d, at(0))); break;
      case Formula::reciprocal: put(0, Reciprocal<kA>(d, at(0))); break;
      case Formula::difference_of_products:
        put(0, DifferenceOfProducts<D>(at(0), at(1), at(2), at(3)));
        break;
      case Formula::normalize: put3(Normalize<kA>(d, v3(0))); break;
      case Formula::lambert: put(0, Lambert(d, at(0))); break;
      case Formula::pow_one_minus: put(0, PowOneMinus<kA>(d, at(0), n_)); break;
      case Formula::phong_specular: put(0, PhongSpecular<kA>(d, v3(0), v3(3), n_)); break;
      case Formula::blinn_specular: {
        const V3<D> N = v3(0), H = v3(3);
        const VF<D> NoH = Dot<D>(N, H);
        put(0, hn::IfThenElseZero(hn::Gt(NoH, hn::Zero(d)), BlinnSpecular<kA>(d, N, H, NoH, n_)));
        break;
      }
      case Formula::beckmann_d: put(0, BeckmannD<kA>(d, at(0), at(1), p[0])); break;
      case Formula::ggx_d: put(0, GgxD<kA>(d, at(0), at(1), p[0])); break;
      case Formula::cook_torrance_g:
        put(0, CookTorranceG<kA>(d, at(0), at(1), at(2), at(3)));
        break;
      case Formula::fresnel_schlick: put(0, FresnelSchlick(d, at(0), p[0])); break;
      case Formula::fresnel_exact: put(0, FresnelExact<kA>(d, at(0), p[0])); break;
      case Formula::attenuation: put(0, Attenuation<kA>(d, at(0), p[0], p[1], p[2], p[3])); break;
      case Formula::reflect_view: {
        const V3<D> N = v3(0), V = v3(3);
        put3(ReflectView<D>(N, V, Dot<D>(N, V)));
        break;
      }
      case Formula::refract_view: {
        const V3<D> N = v3(0), V = v3(3);
        put3(RefractView(d, N, V, Dot<D>(N, V), p[0]));
        break;
      }
      case Formula::barycentric_lerp:
        put(0, BarycentricLerp<D>(at(0), at(1), at(2), at(3), at(4), at(5)));
        break;
      case Formula::perspective_weights: {
        VF<D> b[3];
        PerspectiveWeights(d, at(0), at(1), at(2), at(3), b);
        put(0, b[0]), put(1, b[1]), put(2, b[2]);
        break;
      }
      case Formula::phong_normal: {
        // As ShadingPass forms it (the normal n0 itself where the three are equal, else the
        // sum by BarycentricLerp per component) and ShadePoints renormalises it.
        const V3<D> n0 = v3(3), n1 = v3(6), n2 = v3(9);
        const auto same = hn::And(hn::And(hn::Eq(n0.x, n1.x), hn::Eq(n0.x, n2.x)),
                                  hn::And(hn::And(hn::Eq(n0.y, n1.y), hn::Eq(n0.y, n2.y)),
                                          hn::And(hn::Eq(n0.z, n1.z), hn::Eq(n0.z, n2.z))));
        const V3<D> sum = {BarycentricLerp<D>(at(0), at(1), at(2), n0.x, n1.x, n2.x),
                           BarycentricLerp<D>(at(0), at(1), at(2), n0.y, n1.y, n2.y),
                           BarycentricLerp<D>(at(0), at(1), at(2), n0.z, n1.z, n2.z)};
        put3(Normalize<kA>(d, Select3<D>(same, n0, sum)));
        break;
      }
      case Formula::pow_one_minus_of_four: {
        VF<D> x[4] = {at(0), at(1), at(2), at(3)};
        PowOneMinusOfEach<kA>(d, x, n_);
        for (int k = 0; k < 4; ++k) put(k, x[k]);
        break;
      }
    }
  }
}

void EvaluateFormula(hooks::Formula f, bool accurate, std::size_t n, const float* const* in,
                     float* const* out, const float* p) {
  if (accurate)
    EvaluateMode<true>(f, n, in, out, p);
  else
    EvaluateMode<false>(f, n, in, out, p);
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "backend.hpp"
#include "shadeproof/model/errors.hpp"

#include <hwy/targets.h>

namespace shadeproof::fast {
HWY_EXPORT(EvaluateFormula);

namespace hooks {

// The bounds of kernels-inl.h's comments. fresnel_schlick: 3 ulp for c ≥ ½ (10 below, where
// 1 − c rounds); the input-dependent ones (−1) are restated by the formula report's
// contracts (comparisons/formulas/src/contracts.cpp) and asserted over its catalogue.
const std::vector<FormulaInfo>& formulas() {
  static const std::vector<FormulaInfo> table = {
      {Formula::reciprocal_sqrt, "reciprocal_sqrt", 1, 1, 0, 1, 2},
      {Formula::reciprocal, "reciprocal", 1, 1, 0, 0.5, 2},
      {Formula::difference_of_products, "difference_of_products", 4, 1, 0, 1.5, 1.5},
      {Formula::normalize, "normalize", 3, 3, 0, 2.5, 4},
      {Formula::lambert, "lambert", 1, 1, 0, 0, 0},
      {Formula::pow_one_minus, "pow_one_minus", 1, 1, 1, -1, -1},
      {Formula::phong_specular, "phong_specular", 6, 1, 1, -1, -1},
      {Formula::blinn_specular, "blinn_specular", 6, 1, 1, -1, -1},
      {Formula::beckmann_d, "beckmann_d", 2, 1, 1, -1, -1},
      {Formula::ggx_d, "ggx_d", 2, 1, 1, 6, 6},
      {Formula::cook_torrance_g, "cook_torrance_g", 4, 1, 0, 3, 4},
      {Formula::fresnel_schlick, "fresnel_schlick", 1, 1, 1, 3, 3},
      {Formula::fresnel_exact, "fresnel_exact", 1, 1, 1, 8, 10},
      {Formula::attenuation, "attenuation", 1, 1, 4, 2.5, 3.5},
      {Formula::reflect_view, "reflect_view", 6, 3, 0, 2, 2},
      {Formula::refract_view, "refract_view", 6, 3, 1, 4, 4},
      {Formula::barycentric_lerp, "barycentric_lerp", 6, 1, 0, -1, -1},
      {Formula::perspective_weights, "perspective_weights", 4, 3, 0, 1.5, 1.5},
      {Formula::phong_normal, "phong_normal", 12, 3, 0, -1, -1},
      {Formula::pow_one_minus_of_four, "pow_one_minus_of_four", 4, 4, 1, -1, -1},
  };
  return table;
}

void evaluate(Formula formula, Target target, Mode mode, std::size_t n, const float* const* in,
              float* const* out, const float* params) {
  const FormulaInfo& info = formulas().at(static_cast<std::size_t>(formula));
  const detail::Backend* backend = detail::backend_for(target);
  if (backend == nullptr)
    throw model::NotExpressible(std::string("target '") + target_name(target) +
                                "' is not supported by this CPU or build");
  // Padded copies: the kernels work on whole vectors.
  const std::size_t lanes = backend->lanes;
  const std::size_t padded = (n + lanes - 1) / lanes * lanes;
  std::vector<std::vector<float>> a(static_cast<std::size_t>(info.inputs)),
      b(static_cast<std::size_t>(info.outputs));
  std::vector<const float*> ip;
  std::vector<float*> op;
  for (int k = 0; k < info.inputs; ++k) {
    auto& v = a[static_cast<std::size_t>(k)];
    v.assign(padded, 0.5f);
    std::copy(in[k], in[k] + n, v.begin());
    ip.push_back(v.data());
  }
  for (auto& v : b) {
    v.assign(padded, 0.0f);
    op.push_back(v.data());
  }
  const float none[4] = {0, 0, 0, 0};
  // Run the named target's code: force it while this call dispatches, then restore.
  const std::int64_t saved = hwy::SupportedTargets();
  std::int64_t bits = 0;
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
    if (std::string(hwy::TargetName(t)) == backend->name) bits = t;
  hwy::SetSupportedTargetsForTest(bits);
  HWY_DYNAMIC_DISPATCH(EvaluateFormula)(formula, mode == Mode::accurate, padded, ip.data(),
                                        op.data(), params != nullptr ? params : none);
  hwy::SetSupportedTargetsForTest(saved);
  for (int k = 0; k < info.outputs; ++k)
    std::copy(b[static_cast<std::size_t>(k)].begin(), b[static_cast<std::size_t>(k)].begin() +
              static_cast<std::ptrdiff_t>(n), out[k]);
}

std::vector<model::Vec3> vertex_normals(const std::vector<model::Vec3>& world_positions,
                                        const model::Mesh& mesh, model::VertexWeighting weighting) {
  return detail::vertex_normals(world_positions, mesh, weighting);
}

model::Vec3 face_normal(const model::Vec3& p0, const model::Vec3& p1, const model::Vec3& p2) {
  return detail::face_normal(p0, p1, p2);
}

void shade(const model::Scene& scene, Target target, Mode mode, const float P[3],
           const float N[3], float out[3]) {
  const detail::Backend* backend = detail::backend_for(target);
  if (backend == nullptr)
    throw model::NotExpressible(std::string("target '") + target_name(target) +
                                "' is not supported by this CPU or build");
  const detail::Frame frame = detail::prepare_frame(scene, mode, &backend->vertices);
  if (frame.draws.empty()) throw model::NotExpressible("shade: the scene has no object");
  const detail::Draw& draw = frame.draws.front();
  // The point as the kernel receives it from the rasterizer: eye-relative, the anchor
  // fl(P − eye) and the offset (P − eye) − fl(P − eye), both from the double difference.
  const std::size_t lanes = backend->lanes;
  std::vector<std::vector<float>> in(9, std::vector<float>(lanes)), res(3, std::vector<float>(lanes));
  for (int k = 0; k < 3; ++k) {
    const double rel = static_cast<double>(P[k]) - scene.camera.eye[k];
    const auto anchor = static_cast<float>(rel);
    std::fill(in[static_cast<std::size_t>(k)].begin(), in[static_cast<std::size_t>(k)].end(), anchor);
    std::fill(in[static_cast<std::size_t>(6 + k)].begin(), in[static_cast<std::size_t>(6 + k)].end(),
              static_cast<float>(rel - static_cast<double>(anchor)));
    std::fill(in[static_cast<std::size_t>(3 + k)].begin(), in[static_cast<std::size_t>(3 + k)].end(), N[k]);
  }
  const float* ip[9];
  float* op[3];
  for (std::size_t k = 0; k < 9; ++k) ip[k] = in[k].data();
  for (std::size_t k = 0; k < 3; ++k) op[k] = res[k].data();
  backend->shade_points(draw.key, draw.params, lanes, ip, op);
  for (std::size_t k = 0; k < 3; ++k) out[k] = res[k][0];
}

}  // namespace hooks
}  // namespace shadeproof::fast
#endif  // HWY_ONCE
