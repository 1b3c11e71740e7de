// The shading kernel: the lighting equation on whole vectors of surface points in SoA,
//   I = E + Ka⊗Ia + Σᵢ f_att(dᵢ)·{Ka⊗Ia,ᵢ + Kd⊗Id,ᵢ·max(N·L, 0) + Ks⊗Is,ᵢ·spec}
//       + reflect·env(R_v) + refract·env(T_v),
// as a template over the features a draw uses, so that a term no draw needs is not compiled
// into its kernel. Light-uniform choices (point or directional, attenuated or not, n = 0)
// are branches on scalars, taken once per vector for all lanes.
#if defined(SHADEPROOF_FAST_SHADE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHADEPROOF_FAST_SHADE_INL_H_
#undef SHADEPROOF_FAST_SHADE_INL_H_
#else
#define SHADEPROOF_FAST_SHADE_INL_H_
#endif

#include "faults.hpp"
#include "frame.hpp"
#include "kernels-inl.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {

using detail::DrawLight;
using detail::DrawParams;
using detail::KernelKey;
using detail::kSpecKinds;
using detail::Sky;
using detail::SpecKind;

// The `sky` environment (docs/conventions.md), d unit: y ≥ 0 gives
// horizon + (zenith − horizon)·y; y < 0 the ground or the checker colour by the parity of
// floor(n·φ/π) + floor(n·θ/π), φ = atan2(d.z, d.x), θ = acos(d.y). Cell boundaries are where
// the float result may pick the other cell (the problem is discontinuous there).
template <class D>
HWY_INLINE V3<D> SkyColour(D d, const Sky& sky, const V3<D>& dir) {
  const VF<D> y = dir.y;
  const auto upper = hn::Ge(y, hn::Zero(d));
  auto lerp = [&](int c) {
    return hn::MulAdd(hn::Set(d, sky.zenith[c] - sky.horizon[c]), y, hn::Set(d, sky.horizon[c]));
  };
  V3<D> out = {lerp(0), lerp(1), lerp(2)};
  if (hn::AllTrue(d, upper)) return out;
  const auto lower = hn::Not(upper);
  auto checker = hn::And(lower, hn::Lt(y, y));  // none, unless the cells say odd below
  if (sky.cells > 0) {
    const float cells_over_pi = static_cast<float>(sky.cells / 3.14159265358979323846);
    const VF<D> phi = Atan2(d, dir.z, dir.x);
    const VF<D> theta = hn::Acos(d, hn::Max(hn::Min(y, hn::Set(d, 1.0f)), hn::Set(d, -1.0f)));
    const hn::RebindToSigned<D> di;
    const auto i = hn::Add(hn::ConvertTo(di, hn::Floor(hn::Mul(hn::Set(d, cells_over_pi), phi))),
                           hn::ConvertTo(di, hn::Floor(hn::Mul(hn::Set(d, cells_over_pi), theta))));
    const auto odd = hn::RebindMask(d, hn::Eq(hn::And(i, hn::Set(di, 1)), hn::Set(di, 1)));
    checker = hn::And(lower, odd);
  }
  const auto ground = hn::AndNot(checker, lower);
  out.x = hn::IfThenElse(ground, hn::Set(d, sky.ground[0]), out.x);
  out.y = hn::IfThenElse(ground, hn::Set(d, sky.ground[1]), out.y);
  out.z = hn::IfThenElse(ground, hn::Set(d, sky.ground[2]), out.z);
  out.x = hn::IfThenElse(checker, hn::Set(d, sky.checker[0]), out.x);
  out.y = hn::IfThenElse(checker, hn::Set(d, sky.checker[1]), out.y);
  out.z = hn::IfThenElse(checker, hn::Set(d, sky.checker[2]), out.z);
  return out;
}

// Cook–Torrance's specular factor D·G·F/(4(N·L)(N·V))·(N·L) = D·G·F/(4 N·V), per channel.
// Accurate: D from N·(L + V) and |N × (L + V)|², the half vector before its normalisation
// (BeckmannD and GgxD depend only on the angle there): H's rounded length would otherwise
// enter D through cos⁴α, and its second rounding tilt the highlight.
template <SpecKind kSpec, bool kAccurate, class D>
HWY_INLINE V3<D> CookTorranceSpecular(D d, const DrawParams& p, const V3<D>& N, const V3<D>& H,
                                      const V3<D>& L_plus_V, VF<D> NoH, VF<D> NoV, VF<D> NoL,
                                      VF<D> VoH) {
  const VF<D> NoHd = kAccurate ? DotCompensated<D>(N, L_plus_V) : NoH;
  const VF<D> sin2 = kAccurate ? SinSquared<true>(d, N, L_plus_V, NoHd)
                               : SinSquared<false>(d, N, H, NoH);
  constexpr bool kGgx = kSpec == SpecKind::ct_ggx_schlick || kSpec == SpecKind::ct_ggx_exact;
  constexpr bool kExact = kSpec == SpecKind::ct_beckmann_exact || kSpec == SpecKind::ct_ggx_exact;
  const VF<D> D_ = kGgx ? GgxD<kAccurate>(d, NoHd, sin2, p.roughness)
                        : BeckmannD<kAccurate>(d, NoHd, sin2, p.roughness);
  const VF<D> G = CookTorranceG<kAccurate>(d, NoH, NoV, NoL, VoH);
  const VF<D> dg = hn::Mul(hn::Mul(D_, G), Reciprocal<kAccurate>(d, hn::Mul(hn::Set(d, 4.0f), NoV)));
  V3<D> F;
  if constexpr (kExact) {
    F = {FresnelExact<kAccurate>(d, VoH, p.eta[0]), FresnelExact<kAccurate>(d, VoH, p.eta[1]),
         FresnelExact<kAccurate>(d, VoH, p.eta[2])};
  } else {
    F = {FresnelSchlick(d, VoH, p.f0[0]), FresnelSchlick(d, VoH, p.f0[1]),
         FresnelSchlick(d, VoH, p.f0[2])};
  }
  return Scale3<D>(dg, F);
}

// Blinn's specular factor from W, a positive multiple of the half vector (L + V, or the
// accurate kernel's |S − P|·V + (S − P) scaled): the power gives 0 where δ ≥ 1, i.e. where
// N·H ≤ 0, and for n = 0 (where it gives 1) the sign of N·H decides where it is lit. Near
// N·H = 0 the two tests differ only where |N·H| is within the rounding of N (and, for the
// mask, of the dot itself), ~2⁻²³, where (N·H)ⁿ ≤ 2⁻²³ⁿ either way.
// Accurate: BlinnSpecular takes W as it is (its length cancels; N·W has N·H's sign; W = 0
// gives δ = 0/0, NaN, which the power turns into 0). Fast:
// N·H of H = W/‖W‖ by the approximate reciprocal square root (measured: 1480 against 4880
// times the floor on stiff_shininess_1e4 where N·H was formed as (N·W)/‖W‖, whose product
// rounds once more after the cancellation-prone dot).
template <bool kAccurate, class D>
HWY_INLINE VF<D> BlinnDeltaOfHalfMultiple(D d, const V3<D>& N, const V3<D>& W, VF<D>* NoH) {
  if constexpr (kAccurate) {
    *NoH = Dot<D>(N, W);
    return BlinnDelta<true>(d, N, W, *NoH);
  } else {
    // Unguarded: where W = 0, H and so N·H and δ are NaN, and the power and the n = 0 mask
    // below give 0, as they do for the guarded H = 0 (δ = 1).
    V3<D> H = NormalizeNonzero(d, W);
    if (SHADEPROOF_FAULT(kHalfwayUnnormalised)) H = W;  // H = L + V
    *NoH = Dot<D>(N, H);
    return BlinnDelta<false>(d, N, H, *NoH);
  }
}
template <bool kAccurate, class D>
HWY_INLINE V3<D> BlinnOfHalfMultiple(D d, const DrawParams& p, const V3<D>& N, const V3<D>& W) {
  VF<D> NoH;
  const VF<D> delta = BlinnDeltaOfHalfMultiple<kAccurate>(d, N, W, &NoH);
  VF<D> s = SpecularPower<kAccurate>(d, delta, p.shininess);
  if (p.shininess.n == 0.0f) s = hn::IfThenElseZero(hn::Gt(NoH, hn::Zero(d)), s);
  return {s, s, s};
}

// Phong's δ (PhongDelta) of the light's mirror direction R = 2(N·L)N − L.
template <bool kAccurate, class D>
HWY_INLINE VF<D> PhongDeltaOfLight(D d, const V3<D>& N, const V3<D>& L, const V3<D>& V, VF<D> NoL) {
  V3<D> R = {hn::MulSub(hn::Add(NoL, NoL), N.x, L.x),
             hn::MulSub(hn::Add(NoL, NoL), N.y, L.y),
             hn::MulSub(hn::Add(NoL, NoL), N.z, L.z)};  // R = 2(N·L)N − L
  if (SHADEPROOF_FAULT(kReflectSign))  // R = 2(N·L)N + L
    R = Add3<D>(Scale3<D>(hn::Add(NoL, NoL), N), L);
  return PhongDelta<kAccurate>(d, R, V);
}

// The specular factor of one light at the lanes' points (zero where N·L ≤ 0 is applied by
// the caller), per channel (Phong and Blinn give the same value in each).
template <SpecKind kSpec, bool kAccurate, class D>
HWY_INLINE V3<D> Specular(D d, const DrawParams& p, const V3<D>& N, const V3<D>& L,
                          const V3<D>& V, VF<D> NoL, VF<D> NoV) {
  if constexpr (kSpec == SpecKind::phong) {
    const VF<D> s =
        SpecularPower<kAccurate>(d, PhongDeltaOfLight<kAccurate>(d, N, L, V, NoL), p.shininess);
    return {s, s, s};
  } else if constexpr (kSpec == SpecKind::blinn) {
    return BlinnOfHalfMultiple<kAccurate>(d, p, N, Add3<D>(L, V));
  } else {
    const V3<D> L_plus_V = Add3<D>(L, V);
    V3<D> H = Normalize<kAccurate>(d, L_plus_V);
    if (SHADEPROOF_FAULT(kHalfwayUnnormalised)) H = Add3<D>(L, V);  // H = L + V
    const VF<D> NoH = Dot<D>(N, H);
    const VF<D> VoH = Dot<D>(V, H);
    const V3<D> s =
        CookTorranceSpecular<kSpec, kAccurate>(d, p, N, H, L_plus_V, NoH, NoV, NoL, VoH);
    const auto front = hn::Gt(NoV, hn::Zero(d));
    return {hn::IfThenElseZero(front, s.x), hn::IfThenElseZero(front, s.y),
            hn::IfThenElseZero(front, s.z)};
  }
}

// The generic kernel's specular: the model chosen per draw at run time.
template <bool kAccurate, class D>
HWY_INLINE V3<D> SpecularAnyModel(D d, const DrawParams& p, const V3<D>& N, const V3<D>& L,
                                  const V3<D>& V, VF<D> NoL, VF<D> NoV) {
  switch (p.spec) {
    case SpecKind::none: break;
    case SpecKind::phong: return Specular<SpecKind::phong, kAccurate>(d, p, N, L, V, NoL, NoV);
    case SpecKind::blinn: return Specular<SpecKind::blinn, kAccurate>(d, p, N, L, V, NoL, NoV);
    case SpecKind::ct_beckmann_schlick:
      return Specular<SpecKind::ct_beckmann_schlick, kAccurate>(d, p, N, L, V, NoL, NoV);
    case SpecKind::ct_beckmann_exact:
      return Specular<SpecKind::ct_beckmann_exact, kAccurate>(d, p, N, L, V, NoL, NoV);
    case SpecKind::ct_ggx_schlick:
      return Specular<SpecKind::ct_ggx_schlick, kAccurate>(d, p, N, L, V, NoL, NoV);
    case SpecKind::ct_ggx_exact:
      return Specular<SpecKind::ct_ggx_exact, kAccurate>(d, p, N, L, V, NoL, NoV);
  }
  return {hn::Zero(d), hn::Zero(d), hn::Zero(d)};
}

// The models whose specular factor is a power (1 − δ)ⁿ, raised for a group's lights together.
template <SpecKind kSpec>
inline constexpr bool kPowered = kSpec == SpecKind::phong || kSpec == SpecKind::blinn;

// A lambda the compiler must inline (the kernel's per-light parts, called from two loops).
#ifndef SHADEPROOF_INLINE_LAMBDA
#define SHADEPROOF_INLINE_LAMBDA __attribute__((always_inline))
#endif

// The lights the kernel shades together (ShadePoints): groups of 8, then of 4, then single
// (measured, Blinn n = 40, 8 lights: fast, groups of 8 are 4–9% faster than of 4, which are
// 12% faster than one by one; accurate, groups of 4 are 14% faster than one by one, of 8 a
// further 5%).
inline constexpr std::size_t kLightGroup = 4;

// A light's direction as the accurate kernel's specular terms take it: w, a positive multiple
// of S − P (or of a directional light's L), and its correctly rounded length |w|.
template <class D>
struct LightDirection {
  V3<D> w;
  VF<D> length;
};

// Shades n points (n a multiple of the vector length): in = {Ax, Ay, Az, Nx, Ny, Nz, Ox, Oy,
// Oz} (eye-relative world space, N not necessarily unit), the point being P = A + O: an
// anchor A and a small offset O, so that S − P (the fast mode's (S − A) − O, the accurate
// mode's S − (A + O) in double) and eye − P keep their relative accuracy when the light or
// the eye is near P. in[6..8] null means O = 0. out = {R, G, B}.
// kGrouped: the lights shaded in groups (ShadePoints decides: never for Blinn with n = 0, and
// in the fast mode only for an exponent squared in float), else one by one.
template <SpecKind kSpec, bool kLocalViewer, bool kEnvironment, bool kAccurate, bool kGeneric,
          bool kGrouped>
HWY_NOINLINE void ShadePointsOf(const DrawParams& p, std::size_t n, const float* const* in,
                                float* const* out) {
  using D = hn::ScalableTag<float>;
  const D d;
  const std::size_t N = hn::Lanes(d);
  const VF<D> zero = hn::Zero(d);
  for (std::size_t i = 0; i < n; i += N) {
    const V3<D> A = {hn::LoadU(d, in[0] + i), hn::LoadU(d, in[1] + i), hn::LoadU(d, in[2] + i)};
    const V3<D> O = in[6] == nullptr ? V3<D>{zero, zero, zero}
                                     : V3<D>{hn::LoadU(d, in[6] + i), hn::LoadU(d, in[7] + i),
                                             hn::LoadU(d, in[8] + i)};
    auto from = [&](const V3<D>& origin) { return Sub3<D>(Sub3<D>(origin, A), O); };  // origin − P
    // The interpolated normal as given (accurate mode forms its cosines from it, prepared once
    // per point: Ns) and unit: in accurate mode from the same preparation (as Normalize<true>
    // forms it). Likewise the direction to the eye.
    const V3<D> Nraw = {hn::LoadU(d, in[3] + i), hn::LoadU(d, in[4] + i), hn::LoadU(d, in[5] + i)};
    ScaledVector<D> Ns = {Nraw, zero, zero, zero};
    V3<D> Nrm;
    if constexpr (kAccurate) {
      Ns = ScaleForCosine(d, Nraw);
      Nrm = UnitOf(d, Ns);
    } else {
      Nrm = Normalize<false>(d, Nraw);
    }
    if (SHADEPROOF_FAULT(kNormalNotRenormalised)) Nrm = Nraw;  // |N| < 1 inside a triangle
    const V3<D> view_dir = {hn::Set(d, p.view_dir[0]), hn::Set(d, p.view_dir[1]),
                            hn::Set(d, p.view_dir[2])};
    const bool local_viewer = kGeneric ? p.local_viewer : kLocalViewer;
    const V3<D> to_eye = local_viewer ? from(V3<D>{hn::Set(d, p.eye[0]), hn::Set(d, p.eye[1]),
                                                   hn::Set(d, p.eye[2])})
                                      : view_dir;
    V3<D> V = view_dir;
    VF<D> NoV;
    if constexpr (kAccurate) {
      const ScaledVector<D> Es = ScaleForCosine(d, to_eye);
      if (local_viewer) V = UnitOf(d, Es);
      NoV = CosineBetween(d, Ns, Es);
    } else {
      if (local_viewer) V = Normalize<false>(d, to_eye);
      NoV = Dot<D>(Nrm, V);
    }
    if (kGeneric || p.two_sided) {  // two_sided: N ← −N where N·V < 0
      const auto back = hn::Lt(NoV, zero);
      Nrm = Select3<D>(back, Neg3<D>(Nrm), Nrm);
      if constexpr (kAccurate) Ns.w = Select3<D>(back, Neg3<D>(Ns.w), Ns.w);  // same length
      NoV = hn::Abs(NoV);
    }
    V3<D> I = {hn::Set(d, p.base[0]), hn::Set(d, p.base[1]), hn::Set(d, p.base[2])};
    // The accurate kernel needs no unit L for the diffuse term or Blinn (which takes the half
    // vector unnormalised): its cosine and |S − P| come from S − P formed once (Lw).
    constexpr bool kUnitL = !kAccurate || kGeneric ||
                            (kSpec != SpecKind::none && kSpec != SpecKind::blinn);
    // Accurate: the points in double for S − P (ToPointLight), once per vector of points.
    PointsInDouble<D> Pd;
    if constexpr (kAccurate) Pd = ToDouble(A, O, Ns);
    // One light up to its specular factor: the attenuation, the ambient and diffuse terms,
    // N·L, and L or S − P as the specular needs them.
    // Lw: accurate, a positive multiple of S − P (or of the direction) and its length.
    auto light_terms = [&](std::size_t index, V3<D>& L, LightDirection<D>& Lw, VF<D>& att,
                           VF<D>& NoL, V3<D>& term) SHADEPROOF_INLINE_LAMBDA {
      const DrawLight& light = p.lights[index];
      att = hn::Set(d, 1.0f);
      if (light.directional) {
        L = {hn::Set(d, light.position[0]), hn::Set(d, light.position[1]),
             hn::Set(d, light.position[2])};
        if constexpr (kAccurate) {
          const ScaledVector<D> Ls = ScaleForCosine(d, L);
          Lw = {Ls.w, Ls.length};
          NoL = CosineBetween(d, Ns, Ls);
        }
      } else {
        VF<D> dist;
        if constexpr (kAccurate) {
          // S − P in double: N·(S − P) stays accurate when the light grazes the surface, and
          // |S − P| when the light nearly touches it.
          const LightVector<D> v = ToPointLight(d, Pd, light.position_exact);
          Lw = {v.w, v.length};
          dist = v.dist;
          const auto nonzero = hn::And(hn::Gt(Ns.max_abs, zero), hn::Gt(v.length, zero));
          NoL = CosineFromDot(d, v.dot, Ns.length, v.length, nonzero);
          if constexpr (kUnitL) L = UnitOf(d, v.w, v.length);
        } else {
          // (fl(S) − A) + ((S − fl(S)) − O), rounded: the fast cosines use L alone.
          const V3<D> S = {hn::Set(d, light.position[0]), hn::Set(d, light.position[1]),
                           hn::Set(d, light.position[2])};
          const V3<D> S_lo = {hn::Set(d, light.position_lo[0]), hn::Set(d, light.position_lo[1]),
                              hn::Set(d, light.position_lo[2])};
          L = Normalize<false>(d, Add3<D>(Sub3<D>(S, A), Sub3<D>(S_lo, O)), &dist);
        }
        if (kGeneric || light.attenuated) {
          const bool on = light.attenuated;
          att = Attenuation<kAccurate>(d, dist, on ? light.k0 : 1.0f, on ? light.k1 : 0.0f,
                                       on ? light.k2 : 0.0f, on ? light.att_max : 1.0f);
          if (SHADEPROOF_FAULT(kAttenuationK1K2Swapped) && on)  // 1/(k0 + k2·d + k1·d²)
            att = Attenuation<kAccurate>(d, dist, light.k0, light.k2, light.k1, light.att_max);
        }
      }
      if constexpr (!kAccurate) NoL = Dot<D>(Nrm, L);
      const VF<D> diffuse = SHADEPROOF_FAULT(kNdotLUnclamped) ? NoL : Lambert(d, NoL);
      term = {hn::MulAdd(hn::Set(d, light.diffuse[0]), diffuse, hn::Set(d, light.ambient[0])),
              hn::MulAdd(hn::Set(d, light.diffuse[1]), diffuse, hn::Set(d, light.ambient[1])),
              hn::MulAdd(hn::Set(d, light.diffuse[2]), diffuse, hn::Set(d, light.ambient[2]))};
    };
    // The light's specular factor s added (zero where N·L ≤ 0), then the light's sum to I.
    auto add_light = [&](const DrawLight& light, V3<D> term, VF<D> att, VF<D> NoL,
                         V3<D> s) SHADEPROOF_INLINE_LAMBDA {
      if constexpr (kGeneric || kSpec != SpecKind::none) {
        if (SHADEPROOF_FAULT(kSpecularDropped)) s = {zero, zero, zero};
        auto lit = hn::Gt(NoL, zero);  // spec = 0 where N·L ≤ 0
        if (SHADEPROOF_FAULT(kSpecularBehindLight)) lit = hn::Eq(NoL, NoL);  // every lane
        term.x = hn::MulAdd(hn::Set(d, light.specular[0]), hn::IfThenElseZero(lit, s.x), term.x);
        term.y = hn::MulAdd(hn::Set(d, light.specular[1]), hn::IfThenElseZero(lit, s.y), term.y);
        term.z = hn::MulAdd(hn::Set(d, light.specular[2]), hn::IfThenElseZero(lit, s.z), term.z);
      }
      if (SHADEPROOF_FAULT(kAttenuationOnAmbient) && &light == p.lights.data())
        I = Scale3<D>(att, I);  // f_att·(E + Ka⊗Ia): the global ambient inside the sum
      I = {hn::MulAdd(att, term.x, I.x), hn::MulAdd(att, term.y, I.y),
           hn::MulAdd(att, term.z, I.z)};
    };
    // The lights in groups of 2·kLightGroup, then kLightGroup, then one by one, each group's
    // parts formed for all its lights before the next part (the terms, then the specular
    // powers raised together, then the sums): the lights' long serial chains (the square roots
    // and divisions of S − P and the half vector, the power's squarings) overlap in the
    // processor instead of waiting one after another. Each light's value is formed by the same
    // operations whatever its group, and the sums are added in the lights' order: the same
    // bits. (The generic kernel, the all-features baseline, takes them one by one.)
    std::size_t done = 0;
    auto shade_groups = [&](auto group) SHADEPROOF_INLINE_LAMBDA {
      constexpr std::size_t G = decltype(group)::value;
      for (; done + G <= p.lights.size(); done += G) {
        VF<D> att[G], NoL[G], delta[G], NoH[G];
        V3<D> term[G], s[G];
        // The light vectors and terms, and each light's specular part up to its power: in
        // one loop (accurate), or the specular parts in a second loop after all the lights'
        // terms (fast: 8 lights, Blinn −12%, Phong −6%; accurate 9–12% slower so, its longer
        // light terms then held across the loop).
        auto specular_part = [&](std::size_t j, const V3<D>& L,
                                 const LightDirection<D>& Lw) SHADEPROOF_INLINE_LAMBDA {
          s[j] = {zero, zero, zero};
          if constexpr (kGeneric) {
            s[j] = SpecularAnyModel<kAccurate>(d, p, Nrm, L, V, NoL[j], NoV);
          } else if constexpr (kSpec == SpecKind::phong) {
            delta[j] = PhongDeltaOfLight<kAccurate>(d, Nrm, L, V, NoL[j]);
          } else if constexpr (kSpec == SpecKind::blinn) {
            V3<D> W;
            if constexpr (kUnitL)  // fast: L + V
              W = Add3<D>(L, V);
            else  // accurate: |S − P|·V + (S − P), scaled
              W = {hn::MulAdd(Lw.length, V.x, Lw.w.x), hn::MulAdd(Lw.length, V.y, Lw.w.y),
                   hn::MulAdd(Lw.length, V.z, Lw.w.z)};
            delta[j] = BlinnDeltaOfHalfMultiple<kAccurate>(d, Nrm, W, &NoH[j]);
          } else if constexpr (kSpec != SpecKind::none) {
            s[j] = Specular<kSpec, kAccurate>(d, p, Nrm, L, V, NoL[j], NoV);
          }
        };
        if constexpr (kAccurate) {
          for (std::size_t j = 0; j < G; ++j) {
            V3<D> L;
            LightDirection<D> Lw;
            light_terms(done + j, L, Lw, att[j], NoL[j], term[j]);
            specular_part(j, L, Lw);
          }
        } else {
          V3<D> L[G];
          LightDirection<D> Lw;  // not formed in the fast mode
          for (std::size_t j = 0; j < G; ++j)
            light_terms(done + j, L[j], Lw, att[j], NoL[j], term[j]);
          for (std::size_t j = 0; j < G; ++j) specular_part(j, L[j], Lw);
        }
        if constexpr (!kGeneric && kPowered<kSpec>) {
          if constexpr (!kAccurate && kGrouped)  // the grouped fast n: squared in float
            PowOneMinusInFloatOfEach(d, delta, p.shininess);
          else
            SpecularPowerOfEach<kAccurate>(d, delta, p.shininess);
          for (std::size_t j = 0; j < G; ++j) {
            // Blinn with n = 0 (never grouped): 0 where N·H ≤ 0 (BlinnOfHalfMultiple)
            if constexpr (kSpec == SpecKind::blinn && !kGrouped)
              if (p.shininess.n == 0.0f)
                delta[j] = hn::IfThenElseZero(hn::Gt(NoH[j], zero), delta[j]);
            s[j] = {delta[j], delta[j], delta[j]};
          }
        }
        for (std::size_t j = 0; j < G; ++j) add_light(p.lights[done + j], term[j], att[j], NoL[j], s[j]);
      }
    };
    if constexpr (kGrouped) {
      shade_groups(std::integral_constant<std::size_t, 2 * kLightGroup>());
      shade_groups(std::integral_constant<std::size_t, kLightGroup>());
    }
    shade_groups(std::integral_constant<std::size_t, 1>());
    if constexpr (kGeneric || kEnvironment) {
      if (p.sky.present && p.reflect > 0) {
        const V3<D> R = Normalize<kAccurate>(d, ReflectView<D>(Nrm, V, NoV));
        const V3<D> e = SkyColour(d, p.sky, R);
        const VF<D> k = hn::Set(d, p.reflect);
        I = {hn::MulAdd(k, e.x, I.x), hn::MulAdd(k, e.y, I.y), hn::MulAdd(k, e.z, I.z)};
      }
      if (p.sky.present && p.refract > 0) {
        const float eta = SHADEPROOF_FAULT(kRefractEtaInverted) ? 1.0f / p.ior : p.ior;
        const V3<D> T = Normalize<kAccurate>(d, RefractView(d, Nrm, V, NoV, eta));
        const V3<D> e = SkyColour(d, p.sky, T);
        const VF<D> k = hn::Set(d, p.refract);
        I = {hn::MulAdd(k, e.x, I.x), hn::MulAdd(k, e.y, I.y), hn::MulAdd(k, e.z, I.z)};
      }
    }
    // A non-finite normal or point (inputs that overflowed float32) makes the pixel NaN, so
    // that the render counts it among its non-finite pixels instead of showing a colour that
    // looks valid: max(N·L, 0) would turn the NaN cosine into 0 and leave E + Ka⊗Ia. x·0 is
    // NaN exactly when x is not finite.
    auto probe = [&](const V3<D>& v) {  // 0, or NaN where a component is not finite
      return hn::MulAdd(v.x, zero, hn::MulAdd(v.y, zero, hn::Mul(v.z, zero)));
    };
    const auto invalid = hn::IsNaN(hn::Add(hn::Add(probe(Nraw), probe(A)), probe(O)));
    const VF<D> nan = hn::Set(d, std::numeric_limits<float>::quiet_NaN());
    hn::StoreU(hn::IfThenElse(invalid, nan, I.x), d, out[0] + i);
    hn::StoreU(hn::IfThenElse(invalid, nan, I.y), d, out[1] + i);
    hn::StoreU(hn::IfThenElse(invalid, nan, I.z), d, out[2] + i);
  }
}

// The kernel of a feature set: its lights grouped where that measured faster, the accurate
// kernels with a specular term (8 lights, one thread: Blinn −14%, Phong −8%, GGX −10%,
// Beckmann unchanged) and the fast Phong and Blinn with an exponent squared in float (the
// diffuse kernels, and the fast Cook–Torrance, measured no faster), and only where a group
// can form: the grouped loop, compiled apart, would otherwise slow the lights one by one
// (its register pressure shared: accurate Blinn, 1 light, 10.5 → 12.4 µs).
template <SpecKind kSpec, bool kLocalViewer, bool kEnvironment, bool kAccurate, bool kGeneric>
HWY_NOINLINE void ShadePoints(const DrawParams& p, std::size_t n, const float* const* in,
                              float* const* out) {
  const detail::Exponent& e = p.shininess;
  if constexpr (!kGeneric && kSpec != SpecKind::none) {
    if (p.lights.size() >= kLightGroup &&
        (kAccurate ? kSpec != SpecKind::blinn || e.n != 0.0f
                   : kPowered<kSpec> && e.k != 0 && e.k < detail::kFloatSquaringLimit))
      return ShadePointsOf<kSpec, kLocalViewer, kEnvironment, kAccurate, kGeneric, true>(p, n, in,
                                                                                        out);
  }
  ShadePointsOf<kSpec, kLocalViewer, kEnvironment, kAccurate, kGeneric, false>(p, n, in, out);
}

using ShadeFn = void (*)(const DrawParams&, std::size_t, const float* const*, float* const*);

// The kernels instantiated ahead of time, one per feature set: index
// ((spec·2 + local viewer)·2 + environment)·2 + accurate; the generic kernels follow.
template <int kIndex>
constexpr ShadeFn KernelAt() {
  constexpr auto spec = static_cast<SpecKind>(kIndex / 8);
  return &ShadePoints<spec, (kIndex / 4) % 2 == 1, (kIndex / 2) % 2 == 1, kIndex % 2 == 1,
                      false>;
}
template <int... kIndices>
constexpr auto KernelTable(std::integer_sequence<int, kIndices...>) {
  return std::array<ShadeFn, sizeof...(kIndices) + 2>{
      KernelAt<kIndices>()..., &ShadePoints<SpecKind::none, true, true, false, true>,
      &ShadePoints<SpecKind::none, true, true, true, true>};
}

inline ShadeFn SelectKernel(const KernelKey& key) {
  static constexpr auto table = KernelTable(std::make_integer_sequence<int, kSpecKinds * 8>());
  if (key.generic) return table[kSpecKinds * 8 + (key.accurate ? 1 : 0)];
  const int index = ((static_cast<int>(key.spec) * 2 + (key.local_viewer ? 1 : 0)) * 2 +
                     (key.environment ? 1 : 0)) * 2 + (key.accurate ? 1 : 0);
  return table[static_cast<std::size_t>(index)];
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
