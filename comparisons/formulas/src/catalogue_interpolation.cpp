// The catalogue's interpolation across a triangle: Gouraud's scanline, the barycentric
// (affine) sum, perspective-correct weights and Phong's renormalised normal. The fast path's
// own: BarycentricLerp, PerspectiveWeights and (Phong) BarycentricLerp then Normalize
// (kernels-inl.h, through the hook); it has no scanline formula (see no_hook_reasons).
#include "inputs.hpp"

#include "shadeproof/formulas/interpolation.hpp"

#include <algorithm>

namespace shadeproof::formulas_report::detail {
namespace {

namespace f = shadeproof::formulas;

struct PerspectiveWeights {  // in: b0 b1 b2 w0 w1 w2
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    const auto b = f::perspective_weights(in[0], in[1], in[2], in[3], in[4], in[5]);
    std::copy(b.begin(), b.end(), out);
  }
};
struct ScanlineA {  // in: I1 I2 y1 y2 ys
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    out[0] = f::gouraud_scanline_a(in[0], in[1], in[2], in[3], in[4]);
  }
};

struct Barycentric {  // in: b0 b1 b2 a0 a1 a2
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    out[0] = f::barycentric_affine(in[0], in[1], in[2], in[3], in[4], in[5]);
  }
};
struct PhongNormal {  // in: b0 b1 b2 n0 n1 n2
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    put(out, f::phong_normal(in[0], in[1], in[2], vec(in + 3), vec(in + 6), vec(in + 9)));
  }
};

#if SHADEPROOF_HAVE_FAST
using F = fast::hooks::Formula;

// The rasterizer's inputs to PerspectiveWeights: the planes qᵢ = bᵢ/wᵢ and Σq, each
// evaluated in double and rounded once (raster-inl.h PlaneAt); here from the exact
// quotients, their sum in double.
void adapt_perspective(const float* in, const float*, float* h, float*) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double q = double(in[k]) / double(in[3 + k]);
    h[k] = float(q);
    sum += q;
  }
  h[3] = float(sum);
}

void copy_inputs(int n, const float* in, float* h) { std::copy(in, in + n, h); }
#endif

// Barycentric weights uniform on the triangle (b0 + b1 + b2 = 1 up to the float rounding).
void random_weights(Rng& rng, float* b) {
  const double u = rng.uniform(), v = rng.uniform();
  const double b0 = std::min(u, v), b1 = std::max(u, v) - b0;
  b[0] = float(b0), b[1] = float(b1), b[2] = float(1 - b0 - b1);
}

}  // namespace

std::vector<FormulaDef> interpolation_formulas() {
  std::vector<FormulaDef> out;
  {
    auto d = define<PerspectiveWeights>("perspective_weights",
                                        "Perspective-correct: b_i' = (b_i/w_i)/Σ b_j/w_j", 6, 3,
                                        "b0, b1, b2, w0, w1, w2", "b0', b1', b2'");
#if SHADEPROOF_HAVE_FAST
    d.fast = hooked(hook_id(F::perspective_weights), 4, 3, adapt_perspective, nullptr);
#endif
    auto weights = [](double wlo, double whi) {
      return [wlo, whi](Rng& rng, float* in) {
        const double u = rng.uniform(), v = rng.uniform();
        const double b0 = std::min(u, v), b1 = std::max(u, v) - b0;
        in[0] = float(b0), in[1] = float(b1), in[2] = float(1 - b0 - b1);
        for (int k = 3; k < 6; ++k) in[k] = float(std::pow(10.0, rng.uniform(0, 2)));
        in[3 + int(rng.uniform() * 3) % 3] = float(std::pow(10.0, rng.uniform(wlo, whi)));
      };
    };
    d.sets.push_back({"random w in [1, 100]", {}, weights(0, 2)});
    d.sets.push_back({"w -> 0+ (one w in [1e-30, 1e-6])", {}, weights(-30, -6)});
    d.sets.push_back(nan_inf_set(6));
    out.push_back(std::move(d));
  }
  {
    auto d = define<ScanlineA>("gouraud_scanline",
                               "Gouraud: I_a = I1 − (I1 − I2)(y1 − ys)/(y1 − y2)", 5, 1,
                               "I1, I2, y1, y2, ys", "I_a");
    d.sets.push_back({"random", {}, [](Rng& rng, float* in) {
                        in[0] = float(rng.uniform()), in[1] = float(rng.uniform());
                        in[2] = float(rng.uniform(0, 1000)), in[3] = float(rng.uniform(0, 1000));
                        in[4] = float(double(in[2]) + rng.uniform() * (double(in[3]) - double(in[2])));
                      }});
    d.sets.push_back({"y1 ≈ y2 (adjacent floats)", {}, [](Rng& rng, float* in) {
                        in[0] = float(rng.uniform()), in[1] = float(rng.uniform());
                        in[2] = float(rng.uniform(0, 1000));
                        in[3] = std::nextafter(in[2], kInf);
                        in[4] = rng.uniform() < 0.5 ? in[2] : in[3];
                      }});
    d.sets.push_back({"y1 = y2 (0/0)", {}, [](Rng& rng, float* in) {
                        in[0] = float(rng.uniform()), in[1] = float(rng.uniform());
                        in[2] = in[3] = in[4] = float(rng.uniform(0, 1000));
                      }});
    d.sets.push_back({"y1 ≈ y2 (|y1 − y2| in [1e-6, 1e-3])", {}, [](Rng& rng, float* in) {
                        in[0] = float(rng.uniform()), in[1] = float(rng.uniform());
                        in[2] = float(rng.uniform(0, 10));
                        in[3] = float(double(in[2]) + std::pow(10.0, rng.uniform(-6, -3)));
                        in[4] = float(double(in[2]) + rng.uniform() * (double(in[3]) - double(in[2])));
                      }});
    d.sets.push_back(nan_inf_set(5));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Barycentric>("barycentric_interpolation", "Barycentric: a = b0·a0 + b1·a1 + b2·a2",
                                 6, 1, "b0, b1, b2, a0, a1, a2", "a");
#if SHADEPROOF_HAVE_FAST
    d.fast = hooked(hook_id(F::barycentric_lerp), 6, 1,
                    [](const float* in, const float*, float* h, float*) { copy_inputs(6, in, h); },
                    nullptr);
#endif
    auto attributes = [](double base, double spread) {
      return [=](Rng& rng, float* in) {
        random_weights(rng, in);
        const double s = rng.uniform() < 0.5 ? -1 : 1;
        for (int k = 3; k < 6; ++k) in[k] = float(s * base + rng.uniform(-spread, spread));
      };
    };
    d.sets.push_back({"random a in [0, 1]", {}, attributes(0.5, 0.5)});
    d.sets.push_back({"offset 4 decades (a = ±1e4 + [-1, 1])", {}, attributes(1e4, 1)});
    d.sets.push_back({"offset 7 decades (a = ±1e7 + [-1, 1])", {}, attributes(1e7, 1)});
    d.sets.push_back({"cancelling attributes (a in ±[0.5, 1], opposite signs)", {}, [](Rng& rng, float* in) {
                        random_weights(rng, in);
                        in[3] = float(rng.uniform(0.5, 1)), in[4] = -float(rng.uniform(0.5, 1));
                        in[5] = float(rng.uniform(-1, 1));
                      }});
    d.sets.push_back({"sliver weights (b0 ≈ 1, b1, b2 in [1e-8, 1e-4])", {}, [](Rng& rng, float* in) {
                        in[1] = float(std::pow(10.0, rng.uniform(-8, -4)));
                        in[2] = float(std::pow(10.0, rng.uniform(-8, -4)));
                        in[0] = float(1 - double(in[1]) - double(in[2]));
                        for (int k = 3; k < 6; ++k) in[k] = float(rng.uniform());
                      }});
    d.sets.push_back(nan_inf_set(6));
    out.push_back(std::move(d));
  }
  {
    auto d = define<PhongNormal>("phong_normal_interpolation",
                                 "Phong shading: n = (b0·n0 + b1·n1 + b2·n2)/|…|", 12, 3,
                                 "b0, b1, b2, n0, n1, n2", "n");
#if SHADEPROOF_HAVE_FAST
    d.fast = hooked(hook_id(F::phong_normal), 12, 3,
                    [](const float* in, const float*, float* h, float*) { copy_inputs(12, in, h); },
                    nullptr);
#endif
    d.sets.push_back({"random (normals within 60°)", {}, [](Rng& rng, float* in) {
                        random_weights(rng, in);
                        const Eigen::Vector3d n = random_unit(rng);
                        for (int k = 0; k < 3; ++k) store(in + 3 + 3 * k, at_angle(rng, n, rng.uniform(0, 0.5)));
                      }});
    d.sets.push_back({"equal normals (a flat part)", {}, [](Rng& rng, float* in) {
                        random_weights(rng, in);
                        store(in + 3, random_unit(rng));
                        std::copy(in + 3, in + 6, in + 6), std::copy(in + 3, in + 6, in + 9);
                      }});
    // n1 ≈ −n0 and b0 ≈ b1: Σ bᵢnᵢ nearly cancels (|Σ| ~ 1e-6 … 1e-3).
    d.sets.push_back({"nearly cancelling normals (n1 ≈ −n0, b0 ≈ b1)", {}, [](Rng& rng, float* in) {
                        const double b2 = std::pow(10.0, rng.uniform(-6, -3));
                        const double b0 = (1 - b2) / 2 * (1 + std::pow(10.0, rng.uniform(-6, -3)));
                        in[0] = float(b0), in[1] = float(1 - b2 - b0), in[2] = float(b2);
                        const Eigen::Vector3d u = random_unit(rng);
                        store(in + 3, u);
                        store(in + 6, at_angle(rng, -u, std::pow(10.0, rng.uniform(-6, -3))));
                        store(in + 9, random_unit(rng));
                      }});
    d.sets.push_back(nan_inf_set(12));
    out.push_back(std::move(d));
  }
  return out;
}

const std::vector<NoHook>& no_hook_reasons() {
  static const std::vector<NoHook> reasons = {
      {"refract_cos_t", "not a function of its own: RefractView (kernels-inl.h) forms √k inside T_v"},
      {"ambient", "formed in double at frame set-up (frame_setup.cpp) and rounded once: no float32 formula"},
      {"lambert", "max(N·L, 0) is exact given N·L; N·L itself is measured inside the shading hooks"},
      {"blinn_halfway",
       "not a function of its own: inside the Blinn term (BlinnDeltaOfHalfMultiple, shade-inl.h) "
       "the fast mode normalises W = L + V and the accurate mode never forms H (it takes "
       "W = |S − P|·V + (S − P) unnormalised: its length cancels)"},
      {"sphere_normal", "the fast rasterizer draws no analytic sphere (prepare_frame: NotExpressible)"},
      {"gouraud_scanline", "the fast path interpolates with plane equations (barycentrics), never the scanline formula"},
  };
  return reasons;
}

}  // namespace shadeproof::formulas_report::detail
