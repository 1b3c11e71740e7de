// The catalogue's shading formulas: ambient, Lambert, Phong (R·V)^n, Blinn's halfway vector
// and (N·H)^n, and each attenuation form.
#include "inputs.hpp"

#include "shadeproof/formulas/attenuation.hpp"
#include "shadeproof/formulas/lighting.hpp"

#include <algorithm>

namespace shadeproof::formulas_report::detail {
namespace {

namespace f = shadeproof::formulas;

struct Ambient {  // in: Ka, Ia
  template <class S>
  static void eval(const S* in, const S*, S* out) { put(out, f::ambient(vec(in), vec(in + 3))); }
};
struct Lambert {  // in: N, L
  template <class S>
  static void eval(const S* in, const S*, S* out) { out[0] = f::lambert(vec(in), vec(in + 3)); }
};
struct Phong {  // in: R, V; params: n
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    out[0] = f::phong_specular(vec(in), vec(in + 3), p[0]);
  }
};
struct Halfway {  // in: L, V
  template <class S>
  static void eval(const S* in, const S*, S* out) { put(out, f::blinn_halfway(vec(in), vec(in + 3))); }
};
struct Blinn {  // in: N, H; params: n
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    out[0] = f::blinn_specular(vec(in), vec(in + 3), p[0]);
  }
};
struct InverseSquare {
  template <class S>
  static void eval(const S* in, const S*, S* out) { out[0] = f::attenuation_inverse_square(in[0]); }
};
struct Polynomial {  // params: k0 k1 k2
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    out[0] = f::attenuation_polynomial(in[0], p[0], p[1], p[2]);
  }
};
struct Clamped {
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    out[0] = f::attenuation_clamped(in[0], p[0], p[1], p[2]);
  }
};

// Two unit vectors at angle θ with 1 − cos θ = δ, δ log-uniform in [10^lo, 10^hi]: R·V → 1.
auto near_one(double lo, double hi) {
  return [lo, hi](Rng& rng, float* in) {
    const Eigen::Vector3d a = random_unit(rng);
    const double delta = std::pow(10.0, rng.uniform(lo, hi));
    store(in, a), store(in + 3, at_angle(rng, a, std::acos(1 - delta)));
  };
}

void random_pair(Rng& rng, float* in) {
  const Eigen::Vector3d a = random_unit(rng);
  store(in, a), store(in + 3, at_angle(rng, a, std::acos(rng.uniform())));
}

// The specular sets: shininess 1, 10³, 10⁴, 10⁵, random and with R·V (N·H) → 1 where
// (1 − δ)ⁿ is neither 0 nor 1: δ ∈ [1e-2/n, 10/n] (at most 0.1: R·V stays near 1).
std::vector<InputSet> specular_sets() {
  std::vector<InputSet> sets;
  for (float n : {1.0f, 1e3f, 1e4f, 1e5f}) {
    const std::string name = "n=" + std::to_string(int(n));
    sets.push_back({"random " + name, {n}, random_pair});
    const double l = std::log10(double(n));
    sets.push_back({"near 1 " + name, {n}, near_one(-2 - l, std::min(1 - l, -1.0))});
  }
  sets.push_back(nan_inf_set(6, {100.0f}));
  return sets;
}

// The fast path's attenuation min(1/(k0 + k1·d + k2·d²), max): k from the set's parameters,
// or (0, 0, 1) for the inverse square law.
FastForm fast_attenuation(bool k_from_params, float max) {
  return hooked(hook_id(fast::hooks::Formula::attenuation), 1, 1,
          [=](const float* in, const float* p, float* h, float* hp) {
            h[0] = in[0];
            for (int i = 0; i < 3; ++i) hp[i] = k_from_params ? p[i] : (i == 2 ? 1.0f : 0.0f);
            hp[3] = max;
          },
          nullptr);
}

std::vector<InputSet> distance_sets(std::vector<float> k) {
  auto log_d = [](double lo, double hi) {
    return [lo, hi](Rng& rng, float* in) { in[0] = float(std::pow(10.0, rng.uniform(lo, hi))); };
  };
  std::vector<InputSet> sets = {
      {"random d in [0.1, 100]", k, log_d(-1, 2)},
      {"d -> 0 (d in [1e-30, 1e-3])", k, log_d(-30, -3)},
      {"d = 1e10", k, [](Rng&, float* in) { in[0] = 1e10f; }},
      {"d in [1e19, 1e30] (d² overflows)", k, log_d(19, 30)},
  };
  if (!k.empty()) {
    sets.push_back({"k0 = 0, d -> 0", {0.0f, k[1], k[2]}, log_d(-30, -3)});
    sets.push_back({"k0 = 0, random d", {0.0f, k[1], k[2]}, log_d(-1, 2)});
  }
  sets.push_back(nan_inf_set(1, k));
  return sets;
}

}  // namespace

std::vector<FormulaDef> shading_formulas() {
  std::vector<FormulaDef> out;
  {
    auto d = define<Ambient>("ambient", "Ambient: K_a I_a = L_a ⊗ M_a", 6, 3, "Ka, Ia", "Ka⊗Ia");
    auto colours = [](double lo, double hi) {
      return [lo, hi](Rng& rng, float* in) {
        for (int k = 0; k < 6; ++k) in[k] = float(std::pow(10.0, rng.uniform(lo, hi)));
      };
    };
    d.sets.push_back({"random colours in [0.01, 1]", {}, colours(-2, 0)});
    d.sets.push_back({"denormal products (1e-25 … 1e-18)", {}, colours(-25, -18)});
    d.sets.push_back({"near overflow (1e17 … 1e21)", {}, colours(17, 21)});
    d.sets.push_back(nan_inf_set(6));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Lambert>("lambert", "Lambert: max(N·L, 0)", 6, 1, "N, L", "max(N·L, 0)");
    auto at_cos = [](double lo, double hi, double sign) {
      return [=](Rng& rng, float* in) {
        const Eigen::Vector3d N = random_unit(rng);
        store(in, N), store(in + 3, at_angle(rng, N, std::acos(sign * std::pow(10.0, rng.uniform(lo, hi)))));
      };
    };
    d.sets.push_back({"random", {}, random_pair});
    d.sets.push_back({"grazing N·L -> 0+ ([1e-7, 1e-2])", {}, at_cos(-7, -2, 1)});
    d.sets.push_back({"N·L exactly 0 (axis-aligned)", {}, [](Rng& rng, float* in) {
                        const double a = rng.uniform(0, 6.283185307179586);
                        in[0] = in[1] = 0, in[2] = 1;
                        in[3] = float(std::cos(a)), in[4] = float(std::sin(a)), in[5] = 0;
                      }});
    d.sets.push_back({"slightly negative N·L ([-1e-2, -1e-7])", {}, at_cos(-7, -2, -1)});
    d.sets.push_back({"back-facing light", {}, at_cos(-1, 0, -1)});
    d.sets.push_back(nan_inf_set(6));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Phong>("phong_specular", "Phong: max(R·V, 0)^n", 6, 1, "R, V; n",
                           "(R·V)^n");
    d.fast = hooked(hook_id(fast::hooks::Formula::phong_specular), 6, 1,
              [](const float* in, const float* p, float* h, float* hp) {
                std::copy(in, in + 6, h), hp[0] = p[0];
              },
              nullptr);
    d.sets = specular_sets();
    out.push_back(std::move(d));
  }
  {
    auto d = define<Halfway>("blinn_halfway", "Blinn: H = (L + V)/|L + V|", 6, 3, "L, V", "H");
    d.sets.push_back({"random", {}, random_pair});
    d.sets.push_back({"L ≈ −V (‖L + V‖ in [1e-6, 1e-2])", {}, [](Rng& rng, float* in) {
                        const Eigen::Vector3d a = random_unit(rng);
                        const double t = std::pow(10.0, rng.uniform(-6, -2));
                        store(in, a), store(in + 3, at_angle(rng, -a, t));
                      }});
    d.sets.push_back(nan_inf_set(6));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Blinn>("blinn_specular", "Blinn: max(N·H, 0)^n", 6, 1, "N, H; n",
                           "(N·H)^n");
    d.fast = hooked(hook_id(fast::hooks::Formula::blinn_specular), 6, 1,
              [](const float* in, const float* p, float* h, float* hp) {
                std::copy(in, in + 6, h), hp[0] = p[0];
              },
              nullptr);
    d.sets = specular_sets();
    out.push_back(std::move(d));
  }
  {
    auto d = define<InverseSquare>("attenuation_inverse_square", "Attenuation: 1/d²", 1, 1, "d",
                                   "f_att");
    d.fast = fast_attenuation(false, kInf);
    d.sets = distance_sets({});
    out.push_back(std::move(d));
  }
  {
    auto d = define<Polynomial>("attenuation_polynomial", "Attenuation: 1/(k0 + k1·d + k2·d²)",
                                1, 1, "d; k0, k1, k2", "f_att");
    d.fast = fast_attenuation(true, kInf);
    d.sets = distance_sets({1.0f, 0.25f, 0.0625f});
    out.push_back(std::move(d));
  }
  {
    auto d = define<Clamped>("attenuation_clamped", "Attenuation: min(1/(k0 + k1·d + k2·d²), 1)",
                             1, 1, "d; k0, k1, k2", "f_att");
    d.fast = fast_attenuation(true, 1);
    d.sets = distance_sets({1.0f, 0.25f, 0.0625f});
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace shadeproof::formulas_report::detail
