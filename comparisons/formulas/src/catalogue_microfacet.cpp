// The catalogue's Cook–Torrance terms: Beckmann and GGX D, the geometric attenuation G,
// Schlick's and the exact Fresnel F.
#include "inputs.hpp"

#include "shadeproof/formulas/cook_torrance.hpp"

#include <algorithm>

namespace shadeproof::formulas_report::detail {
namespace {

namespace f = shadeproof::formulas;

struct Beckmann {  // in: N·H; params: m
  template <class S>
  static void eval(const S* in, const S* p, S* out) { out[0] = f::beckmann_D(in[0], p[0]); }
};
struct Ggx {  // in: N·H; params: α
  template <class S>
  static void eval(const S* in, const S* p, S* out) { out[0] = f::ggx_D(in[0], p[0]); }
};
struct G {  // in: N·H, N·V, N·L, V·H
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    out[0] = f::cook_torrance_G(in[0], in[1], in[2], in[3]);
  }
};
struct Schlick {  // in: c; params: F0
  template <class S>
  static void eval(const S* in, const S* p, S* out) { out[0] = f::fresnel_schlick(p[0], in[0]); }
};
struct Exact {  // in: c; params: η
  template <class S>
  static void eval(const S* in, const S* p, S* out) { out[0] = f::fresnel_exact(p[0], in[0]); }
};

// The hook's D takes N·H and sin²α = 1 − (N·H)² (the kernels form it as |N×H|²): here the
// correctly rounded sin²α of the float N·H (exact in double: N·H² has 48 bits).
FastForm fast_distribution(int hook) {
  return hooked(hook, 2, 1,
          [](const float* in, const float* p, float* h, float* hp) {
            h[0] = in[0];
            h[1] = static_cast<float>(1.0 - double(in[0]) * double(in[0]));
            hp[0] = p[0];
          },
          nullptr);
}

// The exact Fresnel F depends on η through g = √(η² − 1 + c²), and (g − c) ≈ (η² − 1)/(g + c)
// cancels as η → 1: a relative change u of η moves g − c by η²u/(g(g − c)) relative, F (which
// squares it) by twice that: κ = 2η²(g + c)/(g|η² − 1|), at least 1.
double fresnel_condition(const float* in, const float* p) {
  const double eta = p[0], c = in[0];
  const double e2m1 = (eta - 1) * (eta + 1);
  const double g = std::sqrt(e2m1 + c * c);
  return std::max(1.0, 2 * eta * eta * (g + c) / (g * std::abs(e2m1)));
}

auto log_uniform(double lo, double hi) {
  return [lo, hi](Rng& rng, float* in) { in[0] = float(std::pow(10.0, rng.uniform(lo, hi))); };
}
// N·H = 1 − δ, δ log-uniform in [10^lo, 10^hi]: the lobe's peak.
auto near_one(double lo, double hi) {
  return [lo, hi](Rng& rng, float* in) { in[0] = float(1 - std::pow(10.0, rng.uniform(lo, hi))); };
}

std::vector<InputSet> distribution_sets() {
  std::vector<InputSet> sets;
  for (float r : {1.0f, 0.5f, 0.1f}) {
    const std::string name = "roughness=" + std::to_string(r).substr(0, 4);
    sets.push_back({"random N·H " + name, {r}, [](Rng& rng, float* in) {
                      in[0] = float(rng.uniform(1e-3, 1));
                    }});
  }
  sets.push_back({"roughness=1e-3, N·H -> 1", {1e-3f}, near_one(-8, -5)});
  sets.push_back({"roughness=0.01, N·H -> 1", {0.01f}, near_one(-6, -3)});
  sets.push_back({"roughness=0.5, N·H -> 0+", {0.5f}, log_uniform(-6, -1)});
  sets.push_back(nan_inf_set(1, {0.5f}));
  return sets;
}

}  // namespace

std::vector<FormulaDef> microfacet_formulas() {
  std::vector<FormulaDef> out;
  {
    auto d = define<Beckmann>("beckmann_D", "Cook–Torrance D (Beckmann): exp(−tan²α/m²)/(πm²cos⁴α)",
                              1, 1, "N·H; m", "D");
    d.fast = fast_distribution(hook_id(fast::hooks::Formula::beckmann_d));
    d.sets = distribution_sets();
    out.push_back(std::move(d));
  }
  {
    auto d = define<Ggx>("ggx_D", "Cook–Torrance D (GGX): α²/(π((N·H)²(α²−1)+1)²)", 1, 1,
                         "N·H; α", "D");
    d.fast = fast_distribution(hook_id(fast::hooks::Formula::ggx_d));
    d.sets = distribution_sets();
    out.push_back(std::move(d));
  }
  {
    auto d = define<G>("cook_torrance_G", "Cook–Torrance G = min(1, 2(N·H)(N·V)/(V·H), …)", 4, 1,
                       "N·H, N·V, N·L, V·H", "G");
    d.fast = hooked(hook_id(fast::hooks::Formula::cook_torrance_g), 4, 1,
              [](const float* in, const float*, float* h, float*) { std::copy(in, in + 4, h); },
              nullptr);
    d.sets.push_back({"random in (0, 1]", {}, [](Rng& rng, float* in) {
                        for (int k = 0; k < 4; ++k) in[k] = float(rng.uniform(1e-3, 1));
                      }});
    d.sets.push_back({"grazing N·L, N·V in [1e-7, 1e-2]", {}, [](Rng& rng, float* in) {
                        in[0] = float(rng.uniform(0.5, 1)), in[3] = float(rng.uniform(0.1, 1));
                        in[1] = float(std::pow(10.0, rng.uniform(-7, -2)));
                        in[2] = float(std::pow(10.0, rng.uniform(-7, -2)));
                      }});
    d.sets.push_back(nan_inf_set(4));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Schlick>("fresnel_schlick", "Schlick: F0 + (1 − F0)(1 − c)⁵", 1, 1, "c; F0",
                             "F");
    d.fast = hooked(hook_id(fast::hooks::Formula::fresnel_schlick), 1, 1,
              [](const float* in, const float* p, float* h, float* hp) { h[0] = in[0], hp[0] = p[0]; },
              nullptr);
    for (float f0 : {0.04f, 0.9f}) {
      const std::string name = "F0=" + std::to_string(f0).substr(0, 4);
      d.sets.push_back({"random c " + name, {f0}, [](Rng& rng, float* in) { in[0] = float(rng.uniform()); }});
      d.sets.push_back({"grazing c in [1e-7, 1e-2] " + name, {f0}, log_uniform(-7, -2)});
    }
    d.sets.push_back(nan_inf_set(1, {0.04f}));
    out.push_back(std::move(d));
  }
  {
    auto d = define<Exact>("fresnel_exact", "Fresnel (exact, unpolarised dielectric)", 1, 1,
                           "c; η", "F");
    d.condition = fresnel_condition;
    d.fast = hooked(hook_id(fast::hooks::Formula::fresnel_exact), 1, 1,
              [](const float* in, const float* p, float* h, float* hp) { h[0] = in[0], hp[0] = p[0]; },
              nullptr);
    for (float eta : {1.5f, 2.42f, 1 + 0x1p-20f}) {
      const std::string name = eta < 1.1f ? "eta=1+2^-20" : "eta=" + std::to_string(eta).substr(0, 4);
      d.sets.push_back({"random c " + name, {eta}, [](Rng& rng, float* in) { in[0] = float(rng.uniform(1e-3, 1)); }});
      d.sets.push_back({"grazing c in [1e-7, 1e-2] " + name, {eta}, log_uniform(-7, -2)});
    }
    d.sets.push_back(nan_inf_set(1, {1.5f}));
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace shadeproof::formulas_report::detail
