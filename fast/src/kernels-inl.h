// The fast path's formulas, one lecture term per function, on whole Highway vectors of
// float32 lanes. kAccurate selects the stable formulations (fast/README.md, Modes: "accurate");
// otherwise the cheaper one ("fast" mode). Each contract gives the domain and the bound in
// ulp per result lane that the formula tests (fast/test_hooks.hpp) hold it to; "ulp" is of
// the exact result of the same float inputs.
//
// Per-target include guard (Highway's skeleton): this file is compiled once per target.
#if defined(SHADEPROOF_FAST_KERNELS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHADEPROOF_FAST_KERNELS_INL_H_
#undef SHADEPROOF_FAST_KERNELS_INL_H_
#else
#define SHADEPROOF_FAST_KERNELS_INL_H_
#endif

#include "exponent.hpp"
#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
using VF = hn::Vec<D>;

// Lanes as bits: bit k of the result is lane k of m.
template <class D>
HWY_INLINE std::uint32_t MaskBits(D d, hn::Mask<D> m) {
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(d, m, bits);
  std::uint32_t out = 0;
  for (std::size_t i = 0; i < (hn::Lanes(d) + 7) / 8; ++i) out |= std::uint32_t{bits[i]} << (8 * i);
  return out;
}

template <class D>
struct V3 {
  VF<D> x, y, z;
};

template <class D>
HWY_INLINE V3<D> Sub3(const V3<D>& a, const V3<D>& b) {
  return {hn::Sub(a.x, b.x), hn::Sub(a.y, b.y), hn::Sub(a.z, b.z)};
}
template <class D>
HWY_INLINE V3<D> Add3(const V3<D>& a, const V3<D>& b) {
  return {hn::Add(a.x, b.x), hn::Add(a.y, b.y), hn::Add(a.z, b.z)};
}
template <class D>
HWY_INLINE V3<D> Scale3(VF<D> s, const V3<D>& a) {
  return {hn::Mul(s, a.x), hn::Mul(s, a.y), hn::Mul(s, a.z)};
}
template <class D>
HWY_INLINE V3<D> Neg3(const V3<D>& a) {
  return {hn::Neg(a.x), hn::Neg(a.y), hn::Neg(a.z)};
}
template <class D>
HWY_INLINE V3<D> Select3(hn::Mask<D> m, const V3<D>& yes, const V3<D>& no) {
  return {hn::IfThenElse(m, yes.x, no.x), hn::IfThenElse(m, yes.y, no.y),
          hn::IfThenElse(m, yes.z, no.z)};
}

// Float lanes in double: a vector's lower and upper halves, each promoted to a vector of
// doubles (exact), and back, each rounded once; the scalar target's one lane is its own half.
#if HWY_TARGET == HWY_SCALAR
inline constexpr int kHalves = 1;
template <class D>
using HalfOf = D;
#else
inline constexpr int kHalves = 2;
template <class D>
using HalfOf = hn::Half<D>;
#endif
template <class D>
using DoubleOf = hn::Rebind<double, HalfOf<D>>;
template <class D>
using VDouble = hn::Vec<DoubleOf<D>>;

template <class D>
HWY_INLINE VDouble<D> PromoteHalf(VF<D> v, int half) {
#if HWY_TARGET == HWY_SCALAR
  (void)half;
  return hn::PromoteTo(DoubleOf<D>(), v);
#else
  const HalfOf<D> dh;
  return hn::PromoteTo(DoubleOf<D>(), half == 0 ? hn::LowerHalf(dh, v) : hn::UpperHalf(dh, v));
#endif
}
template <class D>
HWY_INLINE VF<D> DemoteHalves(D d, const VDouble<D> (&x)[kHalves]) {
#if HWY_TARGET == HWY_SCALAR
  return hn::DemoteTo(d, x[0]);
#else
  const HalfOf<D> dh;
  return hn::Combine(d, hn::DemoteTo(dh, x[1]), hn::DemoteTo(dh, x[0]));
#endif
}

// The exact rounding error a·b − fl(a·b) of a product p = fl(a·b). With a fused
// multiply-add it is one FMA; targets without one (SSSE3, SSE4, the scalar fallback:
// HWY_NATIVE_FMA = 0, where MulAdd rounds twice) use Veltkamp's split into 12-bit halves and
// Dekker's exact sum of the partial products. Exact for |a·b| < 2¹⁰⁰, no underflow.
template <class D>
HWY_INLINE VF<D> ProductError(VF<D> a, VF<D> b, VF<D> p) {
#if HWY_NATIVE_FMA
  return hn::MulSub(a, b, p);
#else
  const D d;
  const VF<D> split = hn::Set(d, 4097.0f);  // 2¹² + 1
  const VF<D> ca = hn::Mul(split, a), cb = hn::Mul(split, b);
  const VF<D> a_hi = hn::Sub(ca, hn::Sub(ca, a)), a_lo = hn::Sub(a, a_hi);
  const VF<D> b_hi = hn::Sub(cb, hn::Sub(cb, b)), b_lo = hn::Sub(b, b_hi);
  const VF<D> e = hn::Add(hn::Add(hn::Sub(hn::Mul(a_hi, b_hi), p), hn::Mul(a_hi, b_lo)),
                          hn::Mul(a_lo, b_hi));
  return hn::Add(e, hn::Mul(a_lo, b_lo));
#endif
}

// a·b − c·d by Kahan's FMA algorithm: the rounding error of c·d is recovered exactly and
// added back. Any finite inputs without overflow; max 1.5 ulp (Jeannerod, Louvet, Muller
// 2013; pbrt-v4 DifferenceOfProducts). Without a native FMA both products' errors are
// recovered by ProductError instead: (a·b − c·d) = (p1 − p2) + (e1 − e2), ≤ 2 ulp.
template <class D>
HWY_INLINE VF<D> DifferenceOfProducts(VF<D> a, VF<D> b, VF<D> c, VF<D> d) {
#if HWY_NATIVE_FMA
  const VF<D> cd = hn::Mul(c, d);
  const VF<D> dop = hn::MulSub(a, b, cd);
  const VF<D> err = hn::NegMulAdd(c, d, cd);
  return hn::Add(dop, err);
#else
  const VF<D> p1 = hn::Mul(a, b), p2 = hn::Mul(c, d);
  return hn::Add(hn::Sub(p1, p2), hn::Sub(ProductError<D>(a, b, p1), ProductError<D>(c, d, p2)));
#endif
}

// a·b = ax·bx + ay·by + az·bz by two FMAs. Finite inputs; relative error ≤ 3 ulp of
// |a|·|b| (not of a·b: a dot product of nearly orthogonal vectors cancels).
template <class D>
HWY_INLINE VF<D> Dot(const V3<D>& a, const V3<D>& b) {
  return hn::MulAdd(a.x, b.x, hn::MulAdd(a.y, b.y, hn::Mul(a.z, b.z)));
}

// x + y = s + e exactly, s = fl(x + y) (Knuth's TwoSum, branch-free): finite inputs, no
// overflow. Exact on every target (additions only, round to nearest).
template <class D>
HWY_INLINE VF<D> TwoSumError(VF<D> x, VF<D> y, VF<D> s) {
  const VF<D> yv = hn::Sub(s, x);
  return hn::Add(hn::Sub(x, hn::Sub(s, yv)), hn::Sub(y, yv));
}

// a·b by Ogita, Rump and Oishi's Dot2 (2005): every product's rounding error recovered
// (ProductError) and every partial sum's (TwoSumError), summed and added once, so the result
// is as if formed in twice the working precision and rounded: ≤ 1 ulp of a·b + 2·2⁻⁴⁸·|a|·|b|.
// This is the accurate mode's dot product where the result may cancel (N·L, N·V near
// grazing: 20 ulp of |a||b| there would be hundreds of ulp of the result). Finite inputs,
// |aᵢbᵢ| < 2¹⁰⁰.
template <class D>
HWY_INLINE VF<D> DotCompensated(const V3<D>& a, const V3<D>& b) {
  const VF<D> px = hn::Mul(a.x, b.x), py = hn::Mul(a.y, b.y), pz = hn::Mul(a.z, b.z);
  const VF<D> s1 = hn::Add(px, py);
  const VF<D> s2 = hn::Add(s1, pz);
  const VF<D> err = hn::Add(hn::Add(TwoSumError<D>(px, py, s1), TwoSumError<D>(s1, pz, s2)),
                            hn::Add(hn::Add(ProductError<D>(a.x, b.x, px),
                                            ProductError<D>(a.y, b.y, py)),
                                    ProductError<D>(a.z, b.z, pz)));
  return hn::Add(s2, err);
}

// Barycentric interpolation a = b0·a0 + b1·a1 + b2·a2 (Gouraud's colours, Phong's normal
// components), as b0·a0 + (b1·a1 + b2·a2) with two MulAdds: fused where the target has an
// FMA, two roundings each otherwise (HWY_NATIVE_FMA = 0), so at most three roundings of
// partial sums of |bᵢaᵢ|: error ≤ 3u·Σ|bᵢaᵢ|, i.e. ≤ 3κ ulp of a with κ = Σ|bᵢaᵢ|/|Σbᵢaᵢ|
// (u = 2⁻²⁴), both modes. Finite inputs, no overflow; no special cases (a NaN propagates).
template <class D>
HWY_INLINE VF<D> BarycentricLerp(VF<D> b0, VF<D> b1, VF<D> b2, VF<D> a0, VF<D> a1, VF<D> a2) {
  return hn::MulAdd(b0, a0, hn::MulAdd(b1, a1, hn::Mul(b2, a2)));
}

// Perspective-correct weights b′ᵢ = (bᵢ/wᵢ)/Σⱼ(bⱼ/wⱼ), from qᵢ = bᵢ/wᵢ and q_sum = Σⱼ qⱼ
// as the rasterizer's planes give them: b′ᵢ = qᵢ·(1/q_sum), the reciprocal correctly
// rounded in both modes (it is also the depth w, whose bits coverage must not depend on)
// and shared by the three weights. Given qᵢ and q_sum: ≤ 1.5 ulp of qᵢ/q_sum per weight
// (0.5 for the product, < 1 for the reciprocal's rounding). qᵢ ≥ 0, q_sum > 0 finite, with
// 1/q_sum and the products normal; q_sum = 0 gives ∞·qᵢ (NaN at qᵢ = 0). The rasterizer
// takes w = 1/q_sum from its depth buffer, where the visibility pass put it
// (PerspectiveWeightsFromDepth): the same bits.
template <class V>
HWY_INLINE void PerspectiveWeightsFromDepth(V q0, V q1, V q2, V w, V* b) {
  b[0] = hn::Mul(q0, w), b[1] = hn::Mul(q1, w), b[2] = hn::Mul(q2, w);
}
template <class D>
HWY_INLINE void PerspectiveWeights(D d, VF<D> q0, VF<D> q1, VF<D> q2, VF<D> q_sum, VF<D>* b) {
  PerspectiveWeightsFromDepth(q0, q1, q2, hn::Div(hn::Set(d, 1.0f), q_sum), b);
}

// a × b. Accurate: each component by DifferenceOfProducts (max 1.5 ulp); fast: one FMA
// (unbounded relative error where the component cancels).
template <bool kAccurate, class D>
HWY_INLINE V3<D> Cross(const V3<D>& a, const V3<D>& b) {
  if constexpr (kAccurate) {
    return {DifferenceOfProducts<D>(a.y, b.z, a.z, b.y),
            DifferenceOfProducts<D>(a.z, b.x, a.x, b.z),
            DifferenceOfProducts<D>(a.x, b.y, a.y, b.x)};
  } else {
    return {hn::MulSub(a.y, b.z, hn::Mul(a.z, b.y)), hn::MulSub(a.z, b.x, hn::Mul(a.x, b.z)),
            hn::MulSub(a.x, b.y, hn::Mul(a.y, b.x))};
  }
}

// 1/√x. Accurate: correctly rounded sqrt, then a correctly rounded division (≤ 1 ulp).
// Fast: the hardware estimate refined by one Newton step y ← y(3/2 − x·y²/2): ≤ 2 ulp where
// the estimate has ≥ 12 bits (x86 targets); the scalar target divides. x > 0, finite.
template <bool kAccurate, class D>
HWY_INLINE VF<D> ReciprocalSqrt(D d, VF<D> x) {
#if HWY_TARGET == HWY_SCALAR
  return hn::Div(hn::Set(d, 1.0f), hn::Sqrt(x));
#else
  if constexpr (kAccurate) {
    return hn::Div(hn::Set(d, 1.0f), hn::Sqrt(x));
  } else {
    const VF<D> y = hn::ApproximateReciprocalSqrt(x);
    const VF<D> half_x = hn::Mul(hn::Set(d, 0.5f), x);
    return hn::Mul(y, hn::NegMulAdd(hn::Mul(half_x, y), y, hn::Set(d, 1.5f)));
  }
#endif
}

// 1/x. Accurate: correctly rounded division (0.5 ulp). Fast: the estimate refined by one
// Newton step r ← r(2 − x·r): ≤ 2 ulp on x86 targets; the scalar target divides.
// x finite, nonzero, |x| < 2¹²⁶. Outside that domain both modes give the limit: ±∞ for ±0
// and (fast) subnormal x, 0 or a subnormal beyond 2¹²⁶, NaN for NaN.
template <bool kAccurate, class D>
HWY_INLINE VF<D> Reciprocal(D d, VF<D> x) {
#if HWY_TARGET == HWY_SCALAR
  return hn::Div(hn::Set(d, 1.0f), x);
#else
  if constexpr (kAccurate) {
    return hn::Div(hn::Set(d, 1.0f), x);
  } else {
    // Where the estimate is 0 or ∞ (|x| beyond 2¹²⁶, or subnormal, or ±0) the Newton step
    // gives 0·∞ = NaN or −∞: the estimate itself is then the right limit.
    const VF<D> r = hn::ApproximateReciprocal(x);
    const VF<D> refined = hn::Mul(r, hn::NegMulAdd(x, r, hn::Set(d, 2.0f)));
    return hn::IfThenElse(hn::IsFinite(refined), refined, r);
  }
#endif
}

// The power of two 2^e with 2^e ≤ m < 2^(e+1), for m normal, positive, finite: m's exponent
// bits alone (exact).
template <class D>
HWY_INLINE VF<D> PowerOfTwo(D d, VF<D> m) {
  const hn::RebindToSigned<D> di;
  return hn::BitCast(d, hn::And(hn::BitCast(di, m), hn::Set(di, 0x7F800000)));
}

// Its inverse 2^−e: the exponent bits mirrored around the bias (exact).
template <class D>
HWY_INLINE VF<D> InversePowerOfTwo(D d, VF<D> m) {
  const hn::RebindToSigned<D> di;
  const auto exponent = hn::BitCast(di, PowerOfTwo(d, m));
  return hn::BitCast(d, hn::Sub(hn::Set(di, 0x7F000000), exponent));
}

// A vector prepared for CosineBetween: scaled by a power of two s near 1/max|aᵢ| (exact), the
// correctly rounded length of the scaled vector, max|aᵢ| (0 for the zero vector) and s. Formed
// once per point for the normal, whose cosines with V and every light use it, and once per
// point and light for S − P, whose unit vector and length (UnitOf, LengthOf) come from it too.
template <class D>
struct ScaledVector {
  V3<D> w;
  VF<D> length, max_abs, scale;
};
template <class D>
HWY_INLINE ScaledVector<D> ScaleForCosine(D d, const V3<D>& a) {
  const VF<D> ma = hn::Max(hn::Abs(a.x), hn::Max(hn::Abs(a.y), hn::Abs(a.z)));
  const VF<D> s = InversePowerOfTwo(d, ma);
  const V3<D> wa = Scale3<D>(s, a);
  return {wa, hn::Sqrt(Dot<D>(wa, wa)), ma, s};
}

// w/ℓ, w a vector of correctly rounded length ℓ: each component divided by ℓ. ℓ = 0 (the zero
// vector) gives 0.
template <class D>
HWY_INLINE V3<D> UnitOf(D d, const V3<D>& w, VF<D> length) {
  const auto nonzero = hn::Gt(length, hn::Zero(d));
  return {hn::IfThenElseZero(nonzero, hn::Div(w.x, length)),
          hn::IfThenElseZero(nonzero, hn::Div(w.y, length)),
          hn::IfThenElseZero(nonzero, hn::Div(w.z, length))};
}

// a/|a| from its prepared form (Normalize<accurate>): ≤ 2.5 ulp per component (the scaled
// vector's length is ≥ 1 unless a = 0). The zero vector gives 0.
template <class D>
HWY_INLINE V3<D> UnitOf(D d, const ScaledVector<D>& a) {
  return UnitOf(d, a.w, a.length);
}

// |a| from its prepared form: the scaled length times 1/s = 2^e (exact).
template <class D>
HWY_INLINE VF<D> LengthOf(D d, const ScaledVector<D>& a) {
  return hn::Mul(a.length, PowerOfTwo(d, a.max_abs));
}

// v/|v|, and |v| in *length when asked. Accurate: v is first scaled by a power of two near
// 1/max|vᵢ| (exact; no overflow or underflow in the squares for any finite normal input),
// then each component divided by the correctly rounded length: ≤ 2.5 ulp per component of
// the exact unit vector, for any finite v with a normal largest component. Fast: v times
// ReciprocalSqrt<fast>(v·v): ≤ 4 ulp, for 2⁻⁶³ < |v| < 2⁶³. v = 0 gives 0 in both.
template <bool kAccurate, class D>
HWY_INLINE V3<D> Normalize(D d, const V3<D>& v, VF<D>* length = nullptr) {
  if constexpr (kAccurate) {
    const ScaledVector<D> a = ScaleForCosine(d, v);
    if (length != nullptr) *length = LengthOf(d, a);
    return UnitOf(d, a);
  } else {
    const VF<D> zero = hn::Zero(d);
    const VF<D> len2 = Dot<D>(v, v);
    const auto nonzero = hn::Gt(len2, zero);
    const VF<D> inv = hn::IfThenElseZero(nonzero, ReciprocalSqrt<false>(d, len2));
    if (length != nullptr) *length = hn::Mul(len2, inv);
    return Scale3<D>(inv, v);
  }
}

// Normalize<fast> without its guard for v = 0: v·ReciprocalSqrt<fast>(v·v), ≤ 4 ulp for
// 2⁻⁶³ < |v| < 2⁶³; v = 0 gives NaN (the estimate's ∞ times 0 in the Newton step, or 0·∞
// where the scalar target divides).
template <class D>
HWY_INLINE V3<D> NormalizeNonzero(D d, const V3<D>& v) {
  return Scale3<D>(ReciprocalSqrt<false>(d, Dot<D>(v, v)), v);
}

// The cosine of the angle between a and b, a·b/(|a||b|), from the vectors as given rather
// than from their rounded unit vectors (whose per-component errors of ~1 ulp of 1 would be
// an absolute error of ~1 ulp of 1 in a cosine near 0: the grazing light). Each vector is
// scaled by a power of two (exact, as in Normalize), the dot product is DotCompensated, and
// it is divided by the product of the correctly rounded lengths: ≤ 4 ulp of the cosine plus
// 2·2⁻⁴⁸ for any finite a, b with normal largest components. A zero vector gives 0.
// Both come prepared by ScaleForCosine (once per point for the normal and the direction to
// the eye; once per light for a directional light).
// dot/(|a|·|b|) from the dot product and the two lengths, 0 where `nonzero` is false (either
// vector zero): the cosine's last steps, CosineBetween's and the point lights' (ToPointLight).
template <class D>
HWY_INLINE VF<D> CosineFromDot(D d, VF<D> dot, VF<D> length_a, VF<D> length_b,
                               hn::Mask<D> nonzero) {
  const VF<D> safe = hn::IfThenElse(nonzero, hn::Mul(length_a, length_b), hn::Set(d, 1.0f));
  return hn::IfThenElseZero(nonzero, hn::Div(dot, safe));
}
template <class D>
HWY_INLINE VF<D> CosineBetween(D d, const ScaledVector<D>& a, const ScaledVector<D>& b) {
  const VF<D> zero = hn::Zero(d);
  const auto nonzero = hn::And(hn::Gt(a.max_abs, zero), hn::Gt(b.max_abs, zero));
  return CosineFromDot(d, DotCompensated<D>(a.w, b.w), a.length, b.length, nonzero);
}

// The shaded points in double for the vectors to point lights (ToPointLight), formed once
// per vector of points: P = A + O, an anchor and an offset (floats, exact in double; their
// sum rounded by at most 2⁻⁵³|P|), and the normal's prepared form a.w (ScaleForCosine), by
// halves (kHalves).
template <class D>
struct PointsInDouble {
  VDouble<D> p[kHalves][3], n[kHalves][3];
};
template <class D>
HWY_INLINE PointsInDouble<D> ToDouble(const V3<D>& A, const V3<D>& O, const ScaledVector<D>& N) {
  PointsInDouble<D> out;
  const VF<D> a[3] = {A.x, A.y, A.z}, o[3] = {O.x, O.y, O.z}, n[3] = {N.w.x, N.w.y, N.w.z};
  for (int h = 0; h < kHalves; ++h)
    for (int k = 0; k < 3; ++k) {
      out.p[h][k] = hn::Add(PromoteHalf<D>(a[k], h), PromoteHalf<D>(o[k], h));
      out.n[h][k] = PromoteHalf<D>(n[k], h);
    }
  return out;
}

// The vector from the points to a point light S (eye-relative, in double) as the accurate
// kernel's diffuse and Blinn terms need it. D = S − P is formed in double (each component
// rounded by at most 2⁻⁵³(|Sᵢ| + |Pᵢ|)), and from it, in double, N·D and D·D (N the normal's
// prepared form; three roundings of 2⁻⁵³ each). Each is then rounded once to float, times a
// power of two s (exact) that is 1 where |D| lies in [2⁻⁴⁰, 2⁴⁰] (fl(D·D) in [2⁻⁸⁰, 2⁸⁰])
// and elsewhere brings max|Dᵢ| into [1, 2), so that no float square formed from them over-
// or underflows: w = fl(s·D) (0.5 ulp per component), length = fl(√fl(s²·D·D)) (|s·D| to
// ≤ 0.75 ulp), dot = fl(s·N·D) (0.5 ulp plus 2⁻⁵¹|N||D|(1 + (|S| + |P|)/|D|)), and dist =
// length/s (|D|, exact). The cosine dot/(|N|·length), |N| the prepared normal's rounded
// length, is then within 4.5 ulp plus 2⁻⁵⁰(|S| + |P|)/|D| (absolute) of the exact cosine of
// the same inputs: no cancellation as the light grazes the surface, and none in |D| as it
// nearly touches it. A vector whose lanes are all in range does not form s, and gives a lane
// in range the same bits as a vector that does (s = 1 there): a point's bits do not depend
// on its vector's other lanes. D = 0 gives length 0 and dist 0; any finite S and P are in
// the domain (a NaN gives NaN).
template <class D>
struct LightVector {
  V3<D> w;
  VF<D> length, dot, dist;
};
template <class D>
HWY_INLINE LightVector<D> ToPointLight(D d, const PointsInDouble<D>& pts, const double* S) {
  const DoubleOf<D> dd;
  VDouble<D> Dd[kHalves][3], dot[kHalves], len2[kHalves];
  auto dot3 = [](const VDouble<D>* a, const VDouble<D>* b) {
    return hn::MulAdd(a[0], b[0], hn::MulAdd(a[1], b[1], hn::Mul(a[2], b[2])));
  };
  for (int h = 0; h < kHalves; ++h) {
    for (int k = 0; k < 3; ++k) Dd[h][k] = hn::Sub(hn::Set(dd, S[k]), pts.p[h][k]);
    dot[h] = dot3(pts.n[h], Dd[h]);
    len2[h] = dot3(Dd[h], Dd[h]);
  }
  constexpr float kLo = 0x1p-80f, kHi = 0x1p80f;  // fl(D·D) in range
  VF<D> len2f = DemoteHalves(d, len2);
  const bool all_in_range =  // false for NaN
      hn::AllTrue(d, hn::And(hn::Ge(len2f, hn::Set(d, kLo)), hn::Le(len2f, hn::Set(d, kHi))));
  VDouble<D> inv_s[kHalves];
  if (!all_in_range) {
    const hn::RebindToUnsigned<decltype(dd)> du;
    const VDouble<D> one = hn::Set(dd, 1.0);
    for (int h = 0; h < kHalves; ++h) {
      const VDouble<D> l2 = PromoteHalf<D>(len2f, h);  // the same test, lane for lane
      const auto in_range = hn::And(hn::Ge(l2, hn::Set(dd, double{kLo})),
                                    hn::Le(l2, hn::Set(dd, double{kHi})));
      const VDouble<D> m =
          hn::Max(hn::Abs(Dd[h][0]), hn::Max(hn::Abs(Dd[h][1]), hn::Abs(Dd[h][2])));
      // 2^−e for 2^e ≤ m < 2^(e+1): m's exponent bits mirrored around the bias (m = 0: 2¹⁰²³)
      const auto e = hn::And(hn::BitCast(du, m), hn::Set(du, 0x7FF0000000000000ull));
      const auto inverse = hn::BitCast(dd, hn::Sub(hn::Set(du, 0x7FE0000000000000ull), e));
      const VDouble<D> s = hn::IfThenElse(in_range, one, inverse);
      for (int k = 0; k < 3; ++k) Dd[h][k] = hn::Mul(Dd[h][k], s);
      dot[h] = dot3(pts.n[h], Dd[h]);
      len2[h] = dot3(Dd[h], Dd[h]);
      inv_s[h] = hn::Div(one, s);  // a power of two: exact (0 in float below its range)
    }
    len2f = DemoteHalves(d, len2);
  }
  auto component = [&](int k) {
    VDouble<D> c[kHalves];
    for (int h = 0; h < kHalves; ++h) c[h] = Dd[h][k];
    return DemoteHalves(d, c);
  };
  LightVector<D> out;
  out.w = {component(0), component(1), component(2)};
  out.length = hn::Sqrt(len2f);
  out.dot = DemoteHalves(d, dot);
  out.dist = all_in_range ? out.length : hn::Mul(out.length, DemoteHalves(d, inv_s));
  return out;
}

// Lambert's diffuse factor max(N·L, 0). Exact given N·L.
template <class D>
HWY_INLINE VF<D> Lambert(D d, VF<D> NoL) {
  return hn::Max(NoL, hn::Zero(d));
}

// xᵏ for an integer k ≥ 1 by binary exponentiation (repeated squaring), in the precision of the
// lanes, of every vector of x[] at once (independent chains, one loop: the scalar k's bits are
// tested once for all of them, the same for all lanes): ⌊log₂k⌋ squarings and popcount(k) − 1
// further products. With u the unit roundoff of the lanes' type the relative error is ≤ (k − 1)u
// to first order: x^(2ⁱ) carries (2ⁱ − 1)u after i squarings, and the products of the set bits'
// powers add theirs and one u each. 0 and underflow give 0.
template <class V, std::size_t M>
HWY_INLINE void PowBySquaring(V (&x)[M], std::uint32_t k) {
  for (; (k & 1u) == 0; k >>= 1)  // the lowest set bit's power
    for (V& v : x) v = hn::Mul(v, v);
  V r[M];
  for (std::size_t i = 0; i < M; ++i) r[i] = x[i];
  for (k >>= 1; k != 0; k >>= 1) {
    for (V& v : x) v = hn::Mul(v, v);
    if ((k & 1u) != 0)
      for (std::size_t i = 0; i < M; ++i) r[i] = hn::Mul(r[i], x[i]);
  }
  for (std::size_t i = 0; i < M; ++i) x[i] = r[i];
}

// (1 − δ)ᵏ of float lanes δ in [0, 1] and an integer 1 ≤ k ≤ 2²⁰, formed in double and rounded
// once to float. 1 − δ is exact in double for δ ≥ 2⁻²⁹ (else within 2⁻⁵³ relative), and
// PowBySquaring adds ≤ (k − 1)·2⁻⁵³: in all ≤ k·2⁻⁵³ ≤ 2⁻³³ relative before the rounding,
// so ≤ 0.5 + k·2⁻²⁹ ulp. Every factor is ≤ 1, so a partial power below double's normals
// (2⁻¹⁰²²) means a result that rounds to 0 in float, as the exact one does.
// Of M vectors at once, in place (as PowOneMinusInFloatOfEach below).
template <std::size_t M, class D>
HWY_INLINE void PowOneMinusInDoubleOfEach(D d, VF<D> (&delta)[M], std::uint32_t k) {
  const VDouble<D> one = hn::Set(DoubleOf<D>(), 1.0);
  VDouble<D> x[kHalves * M];
  for (std::size_t i = 0; i < M; ++i)
    for (int h = 0; h < kHalves; ++h)
      x[kHalves * i + h] = hn::Sub(one, PromoteHalf<D>(delta[i], h));
  PowBySquaring(x, k);
  for (std::size_t i = 0; i < M; ++i) {
    VDouble<D> halves[kHalves];
    for (int h = 0; h < kHalves; ++h) halves[h] = x[kHalves * i + h];
    delta[i] = DemoteHalves(d, halves);
  }
}

// (1 − δ)ᵏ in float (the fast mode): x = 1 − δ rounded (≤ u relative: exact for δ ≥ ½, else
// half an ulp of x ≥ ½), then squared in float, ≤ (k − 1)u more: ≤ 0.5 + (exp((2k − 1)·u) − 1)/u
// ulp in all (the rounding of x amplified k times, and the squarings'). x ≤ e.floor gives 0
// (a result below 2⁻¹²⁰; exponent.hpp), so that no partial power is subnormal; the same test
// gives 0 for δ ≥ 1 (x ≤ 0 < e.floor) and for NaN, so any δ may be passed.
// PowOneMinusInFloatOfEach raises M vectors at once: the same operations lane for lane, so the
// same bits, with the M chains of squarings interleaved in one loop over k's bits (the shading
// kernel raises several lights' δ of a vector of points together, so that their serial
// products overlap).
template <std::size_t M, class D>
HWY_INLINE void PowOneMinusInFloatOfEach(D d, VF<D> (&delta)[M], const detail::Exponent& e) {
  for (VF<D>& v : delta) {
    const VF<D> x = hn::Sub(hn::Set(d, 1.0f), v);
    v = hn::IfThenElseZero(hn::Gt(x, hn::Set(d, e.floor)), x);
  }
  PowBySquaring(delta, e.k);
}

// (1 − δ)ⁿ for δ in [0, 1], n > 0 (a specular power written around 1, where it is
// ill-conditioned in the cosine but not in δ); δ ≥ 1 gives 0. Integer n ≤ 2²⁰ (e.k ≠ 0):
// by squaring in double (PowOneMinusInDoubleOfEach), ≤ 0.5 + n·2⁻²⁹ ulp, where in float the
// powers of small 1 − δ would pass through the subnormals (each such product a slow assist;
// double's range keeps them normal); except the fast mode's n < 2¹⁰ (kFloatSquaringLimit),
// squared in float (PowOneMinusInFloatOfEach), ≤ 0.5 + (exp((2n − 1)·u) − 1)/u ulp, results
// below 2⁻¹²⁰ given as 0. Other n: accurate,
// exp(n·log1p(−δ)) with the product n·log1p(−δ) kept as an unevaluated sum yh + yl (FMA
// two-product): ≤ 3 + 2|n·log1p(−δ)| ulp; fast, exp(n·log(1 − δ)) (the rounding of 1 − δ
// amplified n times).
// Of M vectors at once, in place: lane for lane the same operations whatever M, so the same
// bits; the shading kernel raises several lights' δ together so that their serial chains of
// products overlap.
template <bool kAccurate, std::size_t M, class D>
HWY_INLINE void PowOneMinusOfEach(D d, VF<D> (&delta)[M], const detail::Exponent& e) {
  if (!kAccurate && e.k != 0 && e.k < detail::kFloatSquaringLimit)
    return PowOneMinusInFloatOfEach(d, delta, e);  // 0 for δ ≥ 1 and NaN by its floor
  const VF<D> one = hn::Set(d, 1.0f);
  hn::Mask<D> positive[M];
  for (std::size_t i = 0; i < M; ++i) {
    positive[i] = hn::Lt(delta[i], one);
    // Lanes with δ ≥ 1 give 0; their argument is replaced by a harmless 0.
    delta[i] = hn::IfThenElseZero(positive[i], delta[i]);
  }
  if (e.k != 0) {
    PowOneMinusInDoubleOfEach(d, delta, e.k);
  } else {
    const VF<D> vn = hn::Set(d, e.n);
    for (VF<D>& safe : delta) {
      if constexpr (kAccurate) {
        const VF<D> l = hn::Log1p(d, hn::Neg(safe));
        const VF<D> yh = hn::Mul(vn, l);
        const VF<D> yl = ProductError<D>(vn, l, yh);  // the exact rounding error of n·l
        const VF<D> ex = hn::Exp(d, yh);
        safe = hn::MulAdd(ex, yl, ex);
      } else {
        safe = hn::Exp(d, hn::Mul(vn, hn::Log(d, hn::Sub(one, safe))));
      }
    }
  }
  for (std::size_t i = 0; i < M; ++i) delta[i] = hn::IfThenElseZero(positive[i], delta[i]);
}
template <bool kAccurate, class D>
HWY_INLINE VF<D> PowOneMinus(D d, VF<D> delta, const detail::Exponent& e) {
  VF<D> x[1] = {delta};
  PowOneMinusOfEach<kAccurate>(d, x, e);
  return x[0];
}

// Specular factors (1 − δ)ⁿ, in place: 1 for n = 0 (0⁰ = 1, whatever δ), else PowOneMinus.
template <bool kAccurate, std::size_t M, class D>
HWY_INLINE void SpecularPowerOfEach(D d, VF<D> (&delta)[M], const detail::Exponent& n) {
  if (n.n == 0.0f) {
    for (VF<D>& v : delta) v = hn::Set(d, 1.0f);
  } else {
    PowOneMinusOfEach<kAccurate>(d, delta, n);
  }
}
template <bool kAccurate, class D>
HWY_INLINE VF<D> SpecularPower(D d, VF<D> delta, const detail::Exponent& n) {
  VF<D> x[1] = {delta};
  SpecularPowerOfEach<kAccurate>(d, x, n);
  return x[0];
}

// Phong's specular factor max(R·V, 0)ⁿ. Accurate: from δ = 1 − R·V = |R − V|²/2 (exact
// identity for unit R, V; no cancellation near the highlight, where a 1-ulp error in R·V
// becomes ~n ulp); fast: from R·V. n = 0 gives 1 (0⁰ = 1). R, V unit (to 2⁻²² as floats),
// x = R·V > 0, u = 2⁻²⁴: ≤ 3 + 2|n·ln x| + (exp(n·Δδ/(x − Δδ)) − 1)/u ulp, Δδ the error
// of δ, which the power amplifies by ~n/x. Accurate: Δδ ≤ 4uδ + |‖R‖² + ‖V‖² − 2|/2 (the
// identity is exact only for exactly unit vectors: float ones carry ~n ulp here as well);
// fast: Δδ ≤ 6u‖R‖‖V‖ + u. As x → 0 (δ → 1) both grow as 1/x: 1 − δ cancels.
template <bool kAccurate, class D>
HWY_INLINE VF<D> PhongDelta(D d, const V3<D>& R, const V3<D>& V) {
  if constexpr (kAccurate) {
    const V3<D> diff = Sub3<D>(R, V);
    return hn::Mul(hn::Set(d, 0.5f), Dot<D>(diff, diff));
  } else {
    return hn::Sub(hn::Set(d, 1.0f), Dot<D>(R, V));
  }
}
template <bool kAccurate, class D>
HWY_INLINE VF<D> PhongSpecular(D d, const V3<D>& R, const V3<D>& V, const detail::Exponent& n) {
  return SpecularPower<kAccurate>(d, PhongDelta<kAccurate>(d, R, V), n);
}

// Blinn's specular factor max(N·H, 0)ⁿ, N unit. Accurate: H may be any positive multiple W of
// the half vector (L + V unnormalised: its length cancels), and 1 − N·H = |N − Ŵ|²/2,
// Ŵ = W/‖W‖, is formed as |ℓN − W|²/(2‖W‖²), ℓ = fl(√fl(W·W)), with the differences ℓNᵢ − Wᵢ
// fused: ℓ's rounding ε enters δ as δ(1 + ε) + ε²/2 (N·(ℓN − W) = ℓδ), so
// Δδ ≤ 10.5uδ + |‖N‖² − 1|/2 (ε ≤ 2u, the differences u each, their squares' sum 3u, W·W
// 3u, the division 0.5u), with no term from W's length; x = N·Ŵ in the bound of PhongSpecular.
// Fast: δ = 1 − N·H from the given NoH (H unit). n = 0 gives 1.
template <bool kAccurate, class D>
HWY_INLINE VF<D> BlinnDelta(D d, const V3<D>& N, const V3<D>& H, VF<D> NoH) {
  if constexpr (kAccurate) {
    const VF<D> len2 = Dot<D>(H, H);
    const VF<D> len = hn::Sqrt(len2);
    const V3<D> diff = {hn::MulSub(len, N.x, H.x), hn::MulSub(len, N.y, H.y),
                        hn::MulSub(len, N.z, H.z)};
    return hn::Div(hn::Mul(hn::Set(d, 0.5f), Dot<D>(diff, diff)), len2);
  } else {
    return hn::Sub(hn::Set(d, 1.0f), NoH);
  }
}
template <bool kAccurate, class D>
HWY_INLINE VF<D> BlinnSpecular(D d, const V3<D>& N, const V3<D>& H, VF<D> NoH,
                                const detail::Exponent& n) {
  return SpecularPower<kAccurate>(d, BlinnDelta<kAccurate>(d, N, H, NoH), n);
}

// sin²α = 1 − (N·H)². Accurate: |N × H|² (Lagrange's identity; no cancellation as α → 0),
// ≤ 4 ulp; fast: 1 − (N·H)² by one FMA (absolute error ~1 ulp of 1).
template <bool kAccurate, class D>
HWY_INLINE VF<D> SinSquared(D d, const V3<D>& N, const V3<D>& H, VF<D> NoH) {
  if constexpr (kAccurate) {
    const V3<D> c = Cross<true, D>(N, H);
    return Dot<D>(c, c);
  } else {
    return hn::NegMulAdd(NoH, NoH, hn::Set(d, 1.0f));
  }
}

// Beckmann's distribution D = exp(−tan²α/m²)/(π m² cos⁴α), cos α = N·H, m the roughness in
// (0, 1]. Accurate: from t = tan²α = sin2/NoH² alone, with 1/cos⁴α = (1 + t)²:
// D = exp(−t/m² + 2 log1p(t))/(π m²), the exponent kept as an unevaluated sum (its product's
// and its sum's rounding errors, TwoSum and the two-product, added back after exp). Since only
// the ratio sin2/NoH² enters, NoH and sin2 may be N·H and |N × H|² of vectors of any length
// (the same ones): the lengths' rounding errors cancel, where cos⁴α = NoH⁴ of rounded unit
// vectors would carry four times theirs, and the exponent (up to ~80 where D is visible at
// m = 0.1) would turn a 1-ulp error of its rounded value into ~40 ulp of D. Bound: ≤ 4 +
// 2.5·t/m² ulp (the relative error of t, ≤ 2.5 ulp given sin2 and NoH, times t/m²; 1/m² is
// rounded once from double). Fast: the direct form, NoH the cosine of unit vectors.
// NoH ≤ 0 gives 0.
template <bool kAccurate, class D>
HWY_INLINE VF<D> BeckmannD(D d, VF<D> NoH, VF<D> sin2, float m) {
  const VF<D> zero = hn::Zero(d);
  const auto front = hn::Gt(NoH, zero);
  const VF<D> c = hn::IfThenElse(front, NoH, hn::Set(d, 1.0f));
  const VF<D> c2 = hn::Mul(c, c);
  const float inv_pi_m2 = static_cast<float>(1.0 / (3.14159265358979323846 * static_cast<double>(m) * static_cast<double>(m)));
  const VF<D> tan2 = hn::Div(sin2, c2);
  if constexpr (kAccurate) {
    // −1/m² rounded once (from double): the exponent's relative error is D's absolute one.
    const VF<D> neg_inv_m2 = hn::Set(d, static_cast<float>(-1.0 / (static_cast<double>(m) * static_cast<double>(m))));
    // t is capped at 2³⁰ (exp(−2³⁰) = 0 in float) so that t = ∞ (NoH² below the normals)
    // gives 0, not the NaN of the error terms' ∞ − ∞.
    const VF<D> t = hn::Min(tan2, hn::Set(d, 1073741824.0f));
    const VF<D> p = hn::Mul(neg_inv_m2, t);
    const VF<D> p_err = ProductError<D>(neg_inv_m2, t, p);
    const VF<D> l = hn::Log1p(d, t);
    const VF<D> q = hn::Add(l, l);  // exact
    const VF<D> s = hn::Add(p, q);
    const VF<D> s_err = hn::Add(TwoSumError<D>(p, q, s), p_err);
    const VF<D> e = hn::Exp(d, s);
    return hn::IfThenElseZero(front, hn::Mul(hn::MulAdd(e, s_err, e), hn::Set(d, inv_pi_m2)));
  } else {
    const float inv_m2 = 1.0f / (m * m);
    const VF<D> e = hn::Exp(d, hn::Mul(hn::Set(d, -inv_m2), tan2));
    return hn::IfThenElseZero(
        front, hn::Mul(hn::Mul(e, hn::Set(d, inv_pi_m2)), Reciprocal<false>(d, hn::Mul(c2, c2))));
  }
}

// GGX (Trowbridge–Reitz) distribution D = α²/(π((N·H)²(α² − 1) + 1)²), α = roughness in
// (0, 1]. Accurate: the bracket over |N|²|H|² = (N·H)² + |N × H|² (Lagrange's identity),
// D = (α²/π)·(((N·H)² + sin2)/((N·H)²α² + sin2))², sums of positive terms only: NoH and
// sin2 may be N·H and |N × H|² of vectors of any length (the same ones), whose lengths'
// rounding errors then cancel (of rounded unit vectors they would enter D four times):
// ≤ 6 ulp given NoH and sin2 (seven roundings; 4.7 measured for unit inputs). Fast: the bracket (N·H)²α² + sin²α of unit vectors (no
// cancellation as α → 0), ≤ 6 ulp given sin²α. N·H ≤ 0 gives 0.
template <bool kAccurate, class D>
HWY_INLINE VF<D> GgxD(D d, VF<D> NoH, VF<D> sin2, float alpha) {
  const float a2 = alpha * alpha;
  const VF<D> c2 = hn::Mul(NoH, NoH);
  const VF<D> bracket = hn::MulAdd(c2, hn::Set(d, a2), sin2);
  // α²/π from α in double, rounded once (α² rounded in float enters only the bracket).
  const float a2_over_pi = static_cast<float>(static_cast<double>(alpha) * static_cast<double>(alpha) / 3.14159265358979323846);
  const auto front = hn::Gt(NoH, hn::Zero(d));
  if constexpr (kAccurate) {
    // One division, last: ((α²/π)·s·s)/(bracket·bracket), s = (N·H)² + sin2 (4.7 ulp
    // measured where the form with s/bracket squared reached 5.9).
    const VF<D> s = hn::Add(c2, sin2);
    const VF<D> top = hn::Mul(hn::Mul(hn::Set(d, a2_over_pi), s), s);
    return hn::IfThenElseZero(front, hn::Div(top, hn::Mul(bracket, bracket)));
  } else {
    const VF<D> denom = hn::Mul(bracket, bracket);
    return hn::IfThenElseZero(front, hn::Mul(hn::Set(d, a2_over_pi), Reciprocal<false>(d, denom)));
  }
}

// Cook–Torrance geometric attenuation G = min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).
// Cosines in [0, 1], V·H > 0; ≤ 3 ulp (accurate), ≤ 4 ulp (fast).
template <bool kAccurate, class D>
HWY_INLINE VF<D> CookTorranceG(D d, VF<D> NoH, VF<D> NoV, VF<D> NoL, VF<D> VoH) {
  const VF<D> two_noh_over_voh =
      hn::Mul(hn::Add(NoH, NoH), Reciprocal<kAccurate>(d, VoH));
  return hn::Min(hn::Set(d, 1.0f), hn::Mul(two_noh_over_voh, hn::Min(NoV, NoL)));
}

// Schlick's Fresnel approximation F0 + (1 − F0)(1 − c)⁵, c = V·H in [0, 1], F0 in [0, 1]:
// ≤ 3 ulp for c ≥ ½ (1 − c is exact there); ≤ 10 ulp for c < ½, where the rounding of
// 1 − c enters the fifth power (nine roundings' worth of relative error in (1 − c)⁵;
// 5.6 ulp measured over 20000 seeded points of the formula report's catalogue).
template <class D>
HWY_INLINE VF<D> FresnelSchlick(D d, VF<D> c, float f0) {
  const VF<D> m = hn::Sub(hn::Set(d, 1.0f), c);
  const VF<D> m2 = hn::Mul(m, m);
  const VF<D> m5 = hn::Mul(hn::Mul(m2, m2), m);
  return hn::MulAdd(hn::Set(d, 1.0f - f0), m5, hn::Set(d, f0));
}

// The exact Fresnel reflectance of an unpolarised dielectric,
// F = ½((g − c)/(g + c))²(1 + ((c(g + c) − 1)/(c(g − c) + 1))²), g = √(η² − 1 + c²),
// c = V·H in [0, 1], η ≥ 1 (so the radicand is ≥ c² ≥ 0; an FMA forms it): ≤ 8 ulp
// (accurate), ≤ 10 ulp (fast) away from c = 0, where F → 1.
template <bool kAccurate, class D>
HWY_INLINE VF<D> FresnelExact(D d, VF<D> c, float eta) {
  const VF<D> one = hn::Set(d, 1.0f);
  const VF<D> g = hn::Sqrt(hn::MulAdd(c, c, hn::Set(d, eta * eta - 1.0f)));
  const VF<D> gpc = hn::Add(g, c), gmc = hn::Sub(g, c);
  const VF<D> a = hn::Mul(gmc, Reciprocal<kAccurate>(d, gpc));
  const VF<D> b = hn::Mul(hn::MulSub(c, gpc, one), Reciprocal<kAccurate>(d, hn::MulAdd(c, gmc, one)));
  return hn::Mul(hn::Mul(hn::Set(d, 0.5f), hn::Mul(a, a)), hn::MulAdd(b, b, one));
}

// Distance attenuation f_att(d) = min(1/(k0 + k1·d + k2·d²), max): the polynomial by Horner
// with FMAs, `max` 1 for the lecture's clamped form and +∞ otherwise (1/d² is k = (0, 0, 1)).
// d > 0, k ≥ 0 not all 0, and 2⁻¹²⁶ < k0 + k1·d + k2·d² < 2¹²⁶ (Reciprocal's domain): ≤ 2.5
// ulp (accurate), ≤ 3.5 ulp (fast). Outside it, on the SIMD targets, the fast mode's Newton
// step gives −∞ where the polynomial is below 2⁻¹²⁶ (1/d² at d < 2⁻⁶³: the estimate is +∞,
// ∞·(2 − x·∞) = −∞; the exact value is +∞ in float) and `max` (+∞, or 1 clamped) where it
// overflows (d² = ∞: the estimate 0, 0·(2 − ∞·0) = NaN, and Min(NaN, max) = max; the exact
// value is ~0).
template <bool kAccurate, class D>
HWY_INLINE VF<D> Attenuation(D d, VF<D> dist, float k0, float k1, float k2, float max) {
  const VF<D> poly = hn::MulAdd(hn::MulAdd(hn::Set(d, k2), dist, hn::Set(d, k1)), dist,
                                hn::Set(d, k0));
  return hn::Min(Reciprocal<kAccurate>(d, poly), hn::Set(d, max));
}

// The mirrored view vector R_v = 2(N·V)N − V (N, V unit): ≤ 2 ulp of |R_v| = 1 per component.
template <class D>
HWY_INLINE V3<D> ReflectView(const V3<D>& N, const V3<D>& V, VF<D> NoV) {
  const VF<D> two_nov = hn::Add(NoV, NoV);
  return {hn::MulSub(two_nov, N.x, V.x), hn::MulSub(two_nov, N.y, V.y),
          hn::MulSub(two_nov, N.z, V.z)};
}

// Snell's refraction of V entering the surface, η = ior: cos θi = N·V,
// k = 1 − (1 − cos²θi)/η² (the radicand by FMAs: 1 − cos²θi as one fused operation), total
// internal reflection when k < 0 (T_v := R_v), else T_v = −V/η − (√k − cos θi/η)·N.
// N, V unit, η > 0: ≤ 4 ulp of 1 per component away from the TIR boundary, where the
// problem itself is ill-conditioned.
template <class D>
HWY_INLINE V3<D> RefractView(D d, const V3<D>& N, const V3<D>& V, VF<D> NoV, float eta) {
  const VF<D> sin2_i = hn::NegMulAdd(NoV, NoV, hn::Set(d, 1.0f));
  const float inv_eta = 1.0f / eta;
  const float inv_eta2 = static_cast<float>(1.0 / (static_cast<double>(eta) * static_cast<double>(eta)));
  const VF<D> k = hn::NegMulAdd(sin2_i, hn::Set(d, inv_eta2), hn::Set(d, 1.0f));
  const auto tir = hn::Lt(k, hn::Zero(d));
  const VF<D> cos_t = hn::Sqrt(hn::Max(k, hn::Zero(d)));
  const VF<D> coef = hn::NegMulAdd(NoV, hn::Set(d, inv_eta), cos_t);  // √k − cos θi/η
  const VF<D> ie = hn::Set(d, -inv_eta);
  const V3<D> T = {hn::NegMulAdd(coef, N.x, hn::Mul(ie, V.x)),
                   hn::NegMulAdd(coef, N.y, hn::Mul(ie, V.y)),
                   hn::NegMulAdd(coef, N.z, hn::Mul(ie, V.z))};
  return Select3<D>(tir, ReflectView<D>(N, V, NoV), T);
}

// atan2(y, x) in [−π, π] from Highway's Atan on min/max ≤ 1 and the octant: ≤ 4 ulp.
// (0, 0) gives 0.
template <class D>
HWY_INLINE VF<D> Atan2(D d, VF<D> y, VF<D> x) {
  const VF<D> ax = hn::Abs(x), ay = hn::Abs(y);
  const VF<D> hi = hn::Max(ax, ay), lo = hn::Min(ax, ay);
  const auto zero = hn::Eq(hi, hn::Zero(d));
  const VF<D> t = hn::Div(lo, hn::IfThenElse(zero, hn::Set(d, 1.0f), hi));
  VF<D> r = hn::Atan(d, t);
  r = hn::IfThenElse(hn::Gt(ay, ax), hn::Sub(hn::Set(d, 1.57079632679489662f), r), r);
  r = hn::IfThenElse(hn::Lt(x, hn::Zero(d)), hn::Sub(hn::Set(d, 3.14159265358979324f), r), r);
  return hn::IfThenElse(hn::Lt(y, hn::Zero(d)), hn::Neg(r), r);
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
