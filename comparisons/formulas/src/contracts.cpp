// The fast path's contracts (fast/src/kernels-inl.h, hooks::FormulaInfo) as functions of a
// catalogue point: the domain each comment states, and the bound in ulp there. Fixed bounds
// come from hooks::formulas() itself; the input-dependent ones (FormulaInfo < 0) restate the
// comment's expression. Ill-conditioned cases are bounded by a multiple of κ.
#include "inputs.hpp"

#include <cmath>
#include <map>

namespace shadeproof::formulas_report::detail {
namespace {

constexpr double kOutside = std::numeric_limits<double>::quiet_NaN();

bool finite(const float* x, int n) {
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(x[k])) return false;
  return true;
}

// |v| within 2⁻²² of 1: a unit vector rounded to float (the "unit" of the contracts).
bool unit(const float* v) {
  return std::abs(std::sqrt(dot_double(v, v)) - 1) <= 0x1p-22;
}

#if SHADEPROOF_HAVE_FAST
double fixed(fast::hooks::Formula f, bool accurate) {
  const auto& info = fast::hooks::formulas().at(static_cast<std::size_t>(f));
  return accurate ? info.max_ulp_accurate : info.max_ulp_fast;
}

// max(x, 0)ⁿ, x = a·b of nearly unit float vectors (PhongSpecular, BlinnSpecular), in ulp
// (u = 2⁻²⁴ the unit roundoff; a relative error r is at most r/u ulp):
//   the power given δ exactly (PowOneMinus's comment): 3 + 2|n·ln x|, except the fast mode's
//             integer n < 2¹⁰, squared in float: 0.5 + (exp((2n − 1)u) − 1)/u, and 0 where
//             xⁿ < 2⁻¹²⁰ (outside the contract here: xⁿ < 2⁻¹¹⁹);
//   + (exp(n·Δδ/(x − Δδ)) − 1)/u   the error Δδ of δ, which (1 − δ)ⁿ amplifies by ~n/x:
//   Phong accurate  Δδ ≤ 4uδ + |‖a‖² + ‖b‖² − 2|/2   (δ = |a − b|²/2: four roundings, and
//             the identity δ = 1 − a·b holds only for exactly unit vectors);
//   Blinn accurate  Δδ ≤ 10.5uδ + |‖a‖² − 1|/2 + x·|‖b‖ − 1|   (δ of b's direction, whose
//             length cancels: the last term is the difference to a·b itself);
//   fast      Δδ ≤ 6u‖a‖‖b‖ + u               (Dot: 3 ulp of ‖a‖‖b‖, then 1 − a·b rounded).
double power_bound(const float* in, const float* p, bool accurate, bool blinn) {
  if (!finite(in, 6) || !unit(in) || !unit(in + 3) || !(p[0] > 0)) return kOutside;
  const double x = dot_double(in, in + 3);
  if (x <= 0) return 0.5;  // max(x, 0)ⁿ = 0 exactly, or a denormal of the cancelled dot
  const double aa = dot_double(in, in), bb = dot_double(in + 3, in + 3);
  const double u = 0x1p-24, n = p[0];
  double d = 0;
  for (int k = 0; k < 3; ++k) {
    const double diff = double(in[k]) - double(in[3 + k]);
    d += diff * diff;
  }
  double delta_error = 6 * u * std::sqrt(aa * bb) + u;
  if (accurate && blinn)
    delta_error = 10.5 * u * (d / 2) + std::abs(aa - 1) / 2 + x * std::abs(std::sqrt(bb) - 1);
  else if (accurate)
    delta_error = 4 * u * (d / 2) + std::abs(aa + bb - 2) / 2;
  // (1 − (δ + Δδ))ⁿ/(1 − δ)ⁿ − 1 ≤ exp(n·Δδ/(x − Δδ)) − 1: exact, not its linearisation
  // (n·Δδ/x reaches 10⁻² at n = 10⁵ near the highlight).
  if (delta_error >= x) return kOutside;
  double power = 3 + 2 * std::abs(n * std::log(x));
  if (!accurate && n < 1024 && n == std::floor(n)) {  // squared in float (kFloatSquaringLimit)
    if (n * std::log2(x) < -119) return kOutside;          // given as 0
    power = 0.5 + std::expm1((2 * n - 1) * u) / u;
  }
  return power + std::expm1(n * delta_error / (x - delta_error)) / u;
}
#endif

}  // namespace

// The contract of formula `name` (as the catalogue lays out its inputs), or none.
Contract contract_for(const std::string& name) {
  Contract c;
#if SHADEPROOF_HAVE_FAST
  using F = fast::hooks::Formula;
  if (name == "normalize") {
    // Accurate: any finite v with a normal largest component; fast: 2⁻⁶³ < |v| < 2⁶³.
    // Per component, in ulp of that component's exact value.
    c.bound = [](const float* v, const float*, bool accurate) {
      if (!finite(v, 3)) return kOutside;
      const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
      const double len = std::sqrt(dot_double(v, v));
      if (accurate ? m < 0x1p-126 : !(len > 0x1p-63 && len < 0x1p63)) return kOutside;
      return fixed(F::normalize, accurate);
    };
  } else if (name == "reflect") {  // N, V unit: ≤ 2 ulp of |R_v| = 1 per component
    c.absolute = true;
    c.bound = [](const float* in, const float*, bool accurate) {
      if (!finite(in, 6) || !unit(in) || !unit(in + 3)) return kOutside;
      return fixed(F::reflect_view, accurate);
    };
  } else if (name == "refract_T") {  // ≤ 4 ulp of 1 per component, times κ near TIR
    c.absolute = true;
    c.kappa = "κ = (|c| + 1 − c²)/(η²|1 − (1 − c²)/η²|), c = N·L (refraction_condition)";
    c.bound = [](const float* in, const float* p, bool accurate) {
      if (!finite(in, 6) || !unit(in) || !unit(in + 3) || !(p[0] > 0)) return kOutside;
      const double cc = dot_double(in, in + 3);
      const double eta2 = double(p[0]) * double(p[0]);
      const double r = 1 - (1 - cc * cc) / eta2;
      const double kappa = std::max(1.0, (std::abs(cc) + std::abs(1 - cc * cc)) / (eta2 * std::abs(r)));
      return fixed(F::refract_view, accurate) * kappa;
    };
  } else if (name == "face_normal") {
    // In double, rounded once (frame.hpp): ≤ ½ ulp of 1 for the rounding plus the double
    // error 8√3·2⁻⁵³·κ (< 2⁻²⁶·κ ulp of 1) per component, κ = |e1||e2|/|e1 × e2|. Finite
    // points of a non-degenerate triangle (κ ≤ 2⁴⁰).
    c.absolute = true;
    c.kappa = "κ = |e1||e2|/|e1 × e2|, e = p − p0 (frame.hpp face_normal)";
    c.bound = [](const float* in, const float*, bool) {
      if (!finite(in, 9)) return kOutside;
      const Eigen::Vector3d p0(in[0], in[1], in[2]), p1(in[3], in[4], in[5]), p2(in[6], in[7], in[8]);
      const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
      const double area = e1.cross(e2).norm();
      const double kappa = e1.norm() * e2.norm() / area;
      if (!(area > 0) || !(kappa <= 0x1p40)) return kOutside;
      return 0.5 + 0x1p-26 * kappa;
    };
  } else if (name == "barycentric_interpolation") {
    // BarycentricLerp: ≤ 3κ ulp, κ = Σ|bᵢaᵢ|/|Σbᵢaᵢ|; finite inputs, a non-zero sum.
    c.kappa = "κ = Σ|b_i a_i|/|Σ b_i a_i| (kernels-inl.h BarycentricLerp)";
    c.bound = [](const float* in, const float*, bool) {
      if (!finite(in, 6)) return kOutside;
      double sum = 0, abs_sum = 0;
      for (int k = 0; k < 3; ++k) {
        const double t = double(in[k]) * double(in[3 + k]);  // exact
        sum += t, abs_sum += std::abs(t);
      }
      if (!(std::abs(sum) >= 0x1p-126)) return kOutside;
      return 3 * std::max(1.0, abs_sum / std::abs(sum));
    };
  } else if (name == "perspective_weights") {
    // PerspectiveWeights' ≤ 1.5 ulp given qᵢ and Σq, plus < 1 ulp each for their rounding
    // (the rasterizer's planes, fast_variant's adaptation: qᵢ and Σq rounded once each).
    // bᵢ ≥ 0, wᵢ > 0 finite, qᵢ zero or normal, Σq and 1/Σq normal.
    c.bound = [](const float* in, const float*, bool accurate) {
      if (!finite(in, 6)) return kOutside;
      double sum = 0;
      for (int k = 0; k < 3; ++k) {
        if (!(in[k] >= 0) || !(in[3 + k] > 0)) return kOutside;
        const double q = double(in[k]) / double(in[3 + k]);
        if (q != 0 && !(q >= 0x1p-126 && q < 0x1p127)) return kOutside;
        sum += q;
      }
      if (!(sum > 0x1p-126 && sum < 0x1p126)) return kOutside;
      return fixed(F::perspective_weights, accurate) + 2;
    };
  } else if (name == "phong_normal_interpolation") {
    // Three BarycentricLerps (≤ 3u·Σbᵢ|nᵢ| each) tilt the unit Σbᵢnᵢ/|Σbᵢnᵢ| by at most
    // 2·3u·Σbᵢ|nᵢ|/|Σbᵢnᵢ| = 3κ ulp of 1, then Normalize's own bound. Unit normals, bᵢ ≥ 0.
    c.absolute = true;
    c.kappa = "κ = Σ b_i|n_i|/|Σ b_i n_i| (3κ + Normalize's bound, ulp of 1)";
    c.bound = [](const float* in, const float*, bool accurate) {
      if (!finite(in, 12) || !unit(in + 3) || !unit(in + 6) || !unit(in + 9)) return kOutside;
      double s[3] = {0, 0, 0}, weight = 0;
      for (int i = 0; i < 3; ++i) {
        if (!(in[i] >= 0)) return kOutside;
        weight += double(in[i]) * std::sqrt(dot_double(in + 3 + 3 * i, in + 3 + 3 * i));
        for (int k = 0; k < 3; ++k) s[k] += double(in[i]) * double(in[3 + 3 * i + k]);
      }
      const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      if (!(len > 0x1p-60)) return kOutside;
      return fixed(F::normalize, accurate) + 3 * std::max(1.0, weight / len);
    };
  } else if (name == "phong_specular" || name == "blinn_specular") {
    c.kappa = "pow (3 + 2|n ln x|; fast, integer n < 1024: 2n) + n·Δδ/(x·u), x = a·b, "
              "Δδ the error of δ = 1 − x (contracts.cpp)";
    const bool blinn = name == "blinn_specular";
    c.bound = [blinn](const float* in, const float* p, bool accurate) {
      return power_bound(in, p, accurate, blinn);
    };
  } else if (name.rfind("attenuation_", 0) == 0) {
    // d > 0, k ≥ 0 not all 0; and (fast reciprocal) 0 < k0 + k1·d + k2·d² < 2¹²⁶, so that
    // neither the polynomial overflows nor its reciprocal leaves the normal floats.
    const bool square = name == "attenuation_inverse_square";
    c.bound = [square](const float* in, const float* p, bool accurate) {
      const double d = in[0];
      if (!std::isfinite(d) || !(d > 0)) return kOutside;
      const double k0 = square ? 0 : p[0], k1 = square ? 0 : p[1], k2 = square ? 1 : p[2];
      const double poly = k0 + k1 * d + k2 * d * d;
      if (!(poly > 0x1p-126 && poly < 0x1p126)) return kOutside;
      return fixed(F::attenuation, accurate);
    };
  } else if (name == "beckmann_D") {
    // Accurate: ≤ 4 + 5·tan²α/m² ulp for 0 < N·H ≤ 1, m in (0, 1]; the fast mode (the
    // direct form) states no bound.
    c.bound = [](const float* in, const float* p, bool accurate) {
      const double c0 = in[0], m = p[0];
      if (!accurate || !(c0 > 0 && c0 <= 1) || !(m > 0 && m <= 1)) return kOutside;
      const double tan2 = (1 - c0 * c0) / (c0 * c0);
      return 4 + 5 * tan2 / (m * m);
    };
  } else if (name == "ggx_D") {  // 0 < N·H ≤ 1, α in (0, 1]
    c.bound = [](const float* in, const float* p, bool accurate) {
      if (!(in[0] > 0 && in[0] <= 1) || !(p[0] > 0 && p[0] <= 1)) return kOutside;
      return fixed(F::ggx_d, accurate);
    };
  } else if (name == "cook_torrance_G") {  // cosines in [0, 1], V·H > 0
    c.bound = [](const float* in, const float*, bool accurate) {
      for (int k = 0; k < 4; ++k)
        if (!(in[k] >= 0 && in[k] <= 1)) return kOutside;
      if (!(in[3] > 0)) return kOutside;
      return fixed(F::cook_torrance_g, accurate);
    };
  } else if (name == "fresnel_schlick") {
    // c, F0 in [0, 1]: FormulaInfo's 3 ulp for c ≥ ½ (1 − c exact); 10 ulp below, where the
    // rounding of 1 − c enters the fifth power (kernels-inl.h).
    c.bound = [](const float* in, const float* p, bool accurate) {
      if (!(in[0] >= 0 && in[0] <= 1) || !(p[0] >= 0 && p[0] <= 1)) return kOutside;
      return in[0] >= 0.5f ? fixed(F::fresnel_schlick, accurate) : 10.0;
    };
  } else if (name == "fresnel_exact") {
    // c in [0, 1], η ≥ 1, away from c = 0 (here c ≥ 2⁻¹⁰); times κ as η → 1.
    c.kappa = "κ = 2η²(g + c)/(g|η² − 1|), g = √(η² − 1 + c²) (fresnel_condition)";
    c.bound = [](const float* in, const float* p, bool accurate) {
      const double cc = in[0], eta = p[0];
      if (!(cc >= 0x1p-10 && cc <= 1) || !(eta >= 1)) return kOutside;
      const double e2m1 = (eta - 1) * (eta + 1);
      const double g = std::sqrt(e2m1 + cc * cc);
      const double kappa = std::max(1.0, 2 * eta * eta * (g + cc) / (g * std::abs(e2m1)));
      return fixed(F::fresnel_exact, accurate) * kappa;
    };
  }
#else
  (void)name;
#endif
  return c;
}

}  // namespace shadeproof::formulas_report::detail
