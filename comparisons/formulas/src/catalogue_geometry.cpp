// The catalogue's geometric formulas: face normal, normalisation, reflection, Snell's
// refraction (cos θt and T, with TIR).
#include "inputs.hpp"

#include "shadeproof/formulas/normals.hpp"
#include "shadeproof/formulas/reflection.hpp"

#include <algorithm>

namespace shadeproof::formulas_report::detail {
namespace {

namespace f = shadeproof::formulas;

struct FaceNormal {
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    put(out, f::face_normal(vec(in), vec(in + 3), vec(in + 6)));
  }
};
struct Normalize {
  template <class S>
  static void eval(const S* in, const S*, S* out) { put(out, f::normalize(vec(in))); }
};
struct Reflect {  // in: L, N
  template <class S>
  static void eval(const S* in, const S*, S* out) { put(out, f::reflect(vec(in), vec(in + 3))); }
};
struct RefractCos {  // in: L, N; params: η
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    out[0] = f::refract(vec(in), vec(in + 3), p[0]).cos_theta_t;
  }
};
struct RefractT {
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    put(out, f::refract(vec(in), vec(in + 3), p[0]).T);
  }
};
// cos θt = √r, r = 1 − (1 − c²)/η², c = N·L: relative perturbations u of the components and
// of η change r by ≤ 2u(|c| + 1 − c²)/η², so cos θt has κ = (|c| + 1 − c²)/(η² r), at least 1.
double refraction_condition(const float* in, const float* p) {
  const double c = dot_double(in, in + 3);
  const double eta2 = double(p[0]) * double(p[0]);
  const double r = 1 - (1 - c * c) / eta2;
  return std::max(1.0, (std::abs(c) + std::abs(1 - c * c)) / (eta2 * std::abs(r)));
}

// Unit L on N's side at cos θi = c, N random.
void light_at_cos(Rng& rng, float* in, double c) {
  const Eigen::Vector3d N = random_unit(rng);
  store(in, at_angle(rng, N, std::acos(std::clamp(c, -1.0, 1.0))));
  store(in + 3, N);
}

std::vector<InputSet> refraction_sets() {
  std::vector<InputSet> sets;
  const float etas[] = {1 / 1.5f, 1.5f, 2.42f, 1 + 0x1p-20f};
  const char* names[] = {"1/1.5", "1.5", "2.42", "1+2^-20"};
  for (int e = 0; e < 4; ++e) {
    const float eta = etas[e];
    const std::string n = names[e];
    sets.push_back({"random eta=" + n, {eta}, [](Rng& rng, float* in) {
                      light_at_cos(rng, in, rng.uniform());
                    }});
    sets.push_back({"grazing c->0 eta=" + n, {eta}, [](Rng& rng, float* in) {
                      light_at_cos(rng, in, std::pow(10.0, rng.uniform(-7, -2)));
                    }});
    if (eta < 1) {  // the critical angle: sin θc = η; c within 1e-2 … 1e-7 relative of it
      const double cc = std::sqrt(1 - double(eta) * double(eta));
      sets.push_back({"near TIR eta=" + n, {eta}, [cc](Rng& rng, float* in) {
                        const double s = rng.uniform() < 0.5 ? -1 : 1;
                        light_at_cos(rng, in, cc * (1 + s * std::pow(10.0, rng.uniform(-7, -2))));
                      }});
      // At the critical angle itself (cos θt = 0 exactly, up to the rounding of the inputs).
      sets.push_back({"at TIR (critical angle) eta=" + n, {eta}, [cc](Rng& rng, float* in) {
                        light_at_cos(rng, in, cc);
                      }});
    }
  }
  return sets;
}

// Random unit N, V=L mapped to the hook's (N, V) order.
void adapt_light_normal(const float* in, const float* p, float* h, float* hp) {
  std::copy(in + 3, in + 6, h);
  std::copy(in, in + 3, h + 3);
  if (p != nullptr) hp[0] = p[0];
}

void offset_triangle(Rng& rng, float* in, double offset, double size) {
  const Eigen::Vector3d o = offset * random_unit(rng);
  for (int k = 0; k < 3; ++k)
    store(in + 3 * k, o + size * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                 rng.uniform(-1, 1)));
}

#if SHADEPROOF_HAVE_FAST
// The fast path forms the face normal in double (frame_setup.cpp) and rounds it once to the
// kernels' float: the same rounding here.
void fast_face_normal(int, int, const float* in, const float*, float* out) {
  const model::Vec3 n = fast::hooks::face_normal(model::Vec3(in[0], in[1], in[2]),
                                                 model::Vec3(in[3], in[4], in[5]),
                                                 model::Vec3(in[6], in[7], in[8]));
  for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(n[k]);
}
#endif

}  // namespace

std::vector<FormulaDef> geometry_formulas() {
  std::vector<FormulaDef> out;
  {
    auto d = define<FaceNormal>("face_normal", "Face Normal: n = (p1−p0)×(p2−p0)/|…|", 9, 3,
                                "p0, p1, p2", "n");
#if SHADEPROOF_HAVE_FAST
    d.fast.point = fast_face_normal;
#endif
    d.sets.push_back({"random", {}, [](Rng& rng, float* in) { offset_triangle(rng, in, 0, 1); }});
    d.sets.push_back({"sliver (p2 1e-4 off the edge p0p1)", {}, [](Rng& rng, float* in) {
                        const Eigen::Vector3d a = random_unit(rng), b = random_unit(rng);
                        const Eigen::Vector3d off = 1e-4 * random_unit(rng);
                        store(in, a), store(in + 3, b);
                        store(in + 6, a + rng.uniform() * (b - a) + off);
                      }});
    d.sets.push_back({"needle (‖p1−p2‖ = 1e-5)", {}, [](Rng& rng, float* in) {
                        const Eigen::Vector3d a = random_unit(rng), b = random_unit(rng);
                        store(in, a), store(in + 3, b), store(in + 6, b + 1e-5 * random_unit(rng));
                      }});
    for (double o : {1e4, 1e7})
      d.sets.push_back({"offset " + std::to_string(int(std::log10(o))) + " decades, size 1", {},
                        [o](Rng& rng, float* in) { offset_triangle(rng, in, o, 1); }});
    d.sets.push_back(nan_inf_set(9));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Normalize>("normalize", "Normalisation: n ← n/|n|", 3, 3, "v", "v/|v|");
    d.fast = hooked(hook_id(fast::hooks::Formula::normalize), 3, 3,
              [](const float* in, const float*, float* h, float*) { std::copy(in, in + 3, h); },
              nullptr);
    auto scaled = [](double lo, double hi) {
      return [lo, hi](Rng& rng, float* in) {
        store(in, std::pow(10.0, rng.uniform(lo, hi)) * random_unit(rng));
      };
    };
    d.sets.push_back({"random ‖v‖ in [0.1, 10]", {}, scaled(-1, 1)});
    d.sets.push_back({"tiny ‖v‖ in [1e-30, 1e-20] (v·v underflows)", {}, scaled(-30, -20)});
    d.sets.push_back({"denormal components ‖v‖ ~ 1e-40", {}, scaled(-41, -39)});
    d.sets.push_back({"huge ‖v‖ in [1e20, 1e38] (v·v overflows)", {}, scaled(20, 38)});
    d.sets.push_back(nan_inf_set(3));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Reflect>("reflect", "Angle of Reflection: R = 2(N·L)N − L", 6, 3, "L, N", "R");
    d.fast = hooked(hook_id(fast::hooks::Formula::reflect_view), 6, 3, adapt_light_normal, nullptr);
    d.sets.push_back({"random", {}, [](Rng& rng, float* in) {
                        light_at_cos(rng, in, rng.uniform(-1, 1));
                      }});
    d.sets.push_back({"grazing N·L in ±[1e-7, 1e-2]", {}, [](Rng& rng, float* in) {
                        const double s = rng.uniform() < 0.5 ? -1 : 1;
                        light_at_cos(rng, in, s * std::pow(10.0, rng.uniform(-7, -2)));
                      }});
    d.sets.push_back(nan_inf_set(6));
    out.push_back(std::move(d));
  }
  {
    auto d = define<RefractCos>("refract_cos_t",
                                "Snell: cos θt = √(1 − (1/η²)(1 − cos²θi)), 0 at TIR", 6, 1,
                                "L, N; η", "cos θt");
    d.condition = refraction_condition;
    d.sets = refraction_sets();
    d.sets.push_back(nan_inf_set(6, {1.5f}));
    out.push_back(std::move(d));
  }
  {
    auto d = define<RefractT>("refract_T", "Snell: T = −L/η − (cos θt − cos θi/η)N, 0 at TIR",
                              6, 3, "L, N; η", "T");
    d.condition = refraction_condition;
    // The fast path returns R_v at TIR where the lecture's T is 0: those points are excluded.
    d.fast = hooked(hook_id(fast::hooks::Formula::refract_view), 6, 3, adapt_light_normal,
              [](const float* in, const float* p) {
                const double c = dot_double(in, in + 3);
                return 1 - (1 - c * c) / (double(p[0]) * double(p[0])) < 0;
              });
    d.sets = refraction_sets();
    d.sets.push_back(nan_inf_set(6, {1.5f}));
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace shadeproof::formulas_report::detail
