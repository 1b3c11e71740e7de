// The catalogue's lighting equation as a whole (docs/conventions.md, "The lighting
// equation"): the multi-light sum with emission, the direct-illumination equation with one and
// with three attenuated point lights, and the whole Cook–Torrance specular factor. The fast
// path's formulation is its own shading kernel, through hooks::shade.
#include "inputs.hpp"

#include "shadeproof/formulas/attenuation.hpp"
#include "shadeproof/formulas/illumination.hpp"

#include <span>

namespace shadeproof::formulas_report::detail {
namespace {

namespace f = shadeproof::formulas;
using model::Vec3;

// ---- The multi-light sum: three directional lights (f_att = 1), an infinite viewer.
// params: V, Kd, Ks, E, n, then per light L, Id, Is (L and V normalised first, as the
// scene's directions are).
constexpr int kSumLights = 3;
constexpr int kSumLight0 = 13, kSumStride = 9;

template <class S>
f::MaterialTerms<S> sum_material(const S* p) {
  f::MaterialTerms<S> m;
  m.Ka = f::Vec3<S>(S(0), S(0), S(0));
  m.Kd = vec(p + 3), m.Ks = vec(p + 6), m.E = vec(p + 9), m.shininess = p[12];
  m.model = model::SpecularModel::blinn;
  return m;
}

struct MultiLightSum {  // in: N
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    const f::MaterialTerms<S> m = sum_material(p);
    std::vector<f::LightAtPoint<S>> lights;
    for (int i = 0; i < kSumLights; ++i) {
      const S* l = p + kSumLight0 + kSumStride * i;
      const f::Vec3<S> zero(S(0), S(0), S(0));
      lights.push_back({f::normalize(vec(l)), S(1), zero, vec(l + 3), vec(l + 6)});
    }
    const f::Vec3<S> N = f::normalize(vec(in)), V = f::normalize(vec(p));
    put(out, f::Vec3<S>(f::emission(m.E) + f::multiple_lights_sum(m, N, V, lights)));
  }
};

// ---- The direct-illumination equation: point lights with 1/(k0 + k1·d + k2·d²), a local
// viewer. params: eye, Ka, Kd, Ks, E, n, Ia (global), then per light S, Ia, Id, Is, k0, k1, k2.
constexpr int kLight0 = 19, kLightStride = 15;

template <int kLights>
struct DirectIllumination {  // in: P, N
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    f::MaterialTerms<S> m;
    m.Ka = vec(p + 3), m.Kd = vec(p + 6), m.Ks = vec(p + 9), m.E = vec(p + 12);
    m.shininess = p[15];
    m.model = model::SpecularModel::blinn;
    const f::Vec3<S> P = vec(in), N = f::normalize(vec(in + 3));
    const f::Vec3<S> V = f::normalize(f::Vec3<S>(vec(p) - P));
    std::vector<f::LightAtPoint<S>> lights;
    for (int i = 0; i < kLights; ++i) {
      const S* l = p + kLight0 + kLightStride * i;
      const f::Vec3<S> to_light(vec(l) - P);
      const S att = f::attenuation_polynomial(f::length(to_light), l[12], l[13], l[14]);
      lights.push_back({f::normalize(to_light), att, vec(l + 3), vec(l + 6), vec(l + 9)});
    }
    put(out, f::direct_illumination(m, vec(p + 16), N, V, lights));
  }
};

// ---- The whole Cook–Torrance factor D·G·F/(4(N·L)(N·V))·(N·L). in: N, L, V (normalised
// first); params: roughness, distribution (0 Beckmann, 1 GGX), Fresnel (0 Schlick, 1 exact), F0.
struct CookTorrance {
  template <class S>
  static void eval(const S* in, const S* p, S* out) {
    f::CookTorranceParams<S> ct;
    ct.roughness = p[0];
    ct.distribution = p[1] != S(0) ? model::Distribution::ggx : model::Distribution::beckmann;
    ct.fresnel = p[2] != S(0) ? model::FresnelForm::exact : model::FresnelForm::schlick;
    ct.f0 = vec(p + 3);
    put(out, f::cook_torrance_specular(f::normalize(vec(in)), f::normalize(vec(in + 3)),
                                       f::normalize(vec(in + 6)), ct));
  }
};

Vec3 v3(const float* p) { return Vec3(p[0], p[1], p[2]); }

#if SHADEPROOF_HAVE_FAST
// The scene the fast path shades: one material, one (empty) object; its frame set-up forms
// the kernel's parameters exactly as for a rendered scene.
model::Scene base_scene() {
  model::Scene s;
  s.path = "formulas";
  s.materials.emplace_back();
  s.objects.emplace_back();
  s.objects.back().material = 0;
  return s;
}

void shade_point(const model::Scene& s, int target, int mode, const float* P, const float* N,
                 float* out) {
  fast::hooks::shade(s, static_cast<fast::Target>(target), static_cast<fast::Mode>(mode), P, N, out);
}

void fast_multi_light_sum(int target, int mode, const float* in, const float* p, float* out) {
  model::Scene s = base_scene();
  s.viewer = model::Viewer::infinite;
  s.camera.eye = Vec3::Zero();
  s.camera.target = -v3(p);  // V = −forward
  s.camera.up = std::abs(p[1]) > 0.9f * std::hypot(p[0], p[1], p[2]) ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  model::Material& m = s.materials[0];
  m.diffuse = v3(p + 3), m.specular = v3(p + 6), m.emission = v3(p + 9), m.shininess = p[12];
  for (int i = 0; i < kSumLights; ++i) {
    const float* l = p + kSumLight0 + kSumStride * i;
    model::Light light;
    light.type = model::LightType::directional;
    light.direction = -v3(l);
    light.ambient = Vec3::Zero(), light.diffuse = v3(l + 3), light.specular = v3(l + 6);
    s.lights.push_back(light);
  }
  const float P[3] = {0, 0, -1};
  shade_point(s, target, mode, P, in, out);
}

template <int kLights>
void fast_direct(int target, int mode, const float* in, const float* p, float* out) {
  model::Scene s = base_scene();
  s.camera.eye = v3(p);
  s.camera.target = v3(p) + Vec3(0, 0, -1);
  model::Material& m = s.materials[0];
  m.ambient = v3(p + 3), m.diffuse = v3(p + 6), m.specular = v3(p + 9), m.emission = v3(p + 12);
  m.shininess = p[15];
  s.global_ambient = v3(p + 16);
  for (int i = 0; i < kLights; ++i) {
    const float* l = p + kLight0 + kLightStride * i;
    model::Light light;
    light.position = v3(l);
    light.ambient = v3(l + 3), light.diffuse = v3(l + 6), light.specular = v3(l + 9);
    light.attenuation = {model::AttenuationForm::polynomial, l[12], l[13], l[14], false};
    s.lights.push_back(light);
  }
  shade_point(s, target, mode, in, in + 3, out);
}

void fast_cook_torrance(int target, int mode, const float* in, const float* p, float* out) {
  model::Scene s = base_scene();
  s.viewer = model::Viewer::infinite;
  s.camera.eye = Vec3::Zero();
  s.camera.target = -v3(in + 6);
  s.camera.up = std::abs(in[7]) > 0.9f * std::hypot(in[6], in[7], in[8]) ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  model::Material& m = s.materials[0];
  m.specular = Vec3(1, 1, 1);  // Ks⊗Is = 1: the kernel's result is the factor itself
  m.specular_model = model::SpecularModel::cook_torrance;
  m.cook_torrance.roughness = p[0];
  m.cook_torrance.distribution = p[1] != 0 ? model::Distribution::ggx : model::Distribution::beckmann;
  m.cook_torrance.fresnel = p[2] != 0 ? model::FresnelForm::exact : model::FresnelForm::schlick;
  m.cook_torrance.f0 = v3(p + 3);
  model::Light light;
  light.type = model::LightType::directional;
  light.direction = -v3(in + 3);
  light.ambient = light.diffuse = Vec3::Zero();
  s.lights.push_back(light);
  const float P[3] = {0, 0, -1};
  shade_point(s, target, mode, P, in, out);
}
#endif

// ---- Input sets.

// N for a point whose light direction is L (unit, double): N·L = c (N·L → 0⁺, = 0, < 0).
Eigen::Vector3d normal_at_cos(Rng& rng, const Eigen::Vector3d& L, double c) {
  return at_angle(rng, L, std::acos(std::clamp(c, -1.0, 1.0)));
}

using NormalRule = std::function<Eigen::Vector3d(Rng&, const Eigen::Vector3d& L, const Eigen::Vector3d& V)>;

NormalRule random_normal() {
  return [](Rng& rng, const Eigen::Vector3d& L, const Eigen::Vector3d&) {
    return normal_at_cos(rng, L, rng.uniform(-0.2, 1));
  };
}
NormalRule at_cos(double lo, double hi, double sign) {
  return [=](Rng& rng, const Eigen::Vector3d& L, const Eigen::Vector3d&) {
    return normal_at_cos(rng, L, sign * std::pow(10.0, rng.uniform(lo, hi)));
  };
}
// N at angle θ from H = (L + V)/|L + V| with 1 − cos θ in [1e-6, 1e-3]: N·H → 1.
NormalRule near_halfway() {
  return [](Rng& rng, const Eigen::Vector3d& L, const Eigen::Vector3d& V) {
    return at_angle(rng, (L + V).normalized(), std::acos(1 - std::pow(10.0, rng.uniform(-6, -3))));
  };
}

// Three light directions and colours of the multi-light sum's sets (f_att = 1).
std::vector<float> sum_params(double colour, float n) {
  const float c = static_cast<float>(colour);
  std::vector<float> p = {0.3f, 0.4f, 0.866f,  // V
                          0.6f * c, 0.5f * c, 0.4f * c, 0.3f * c, 0.3f * c, 0.3f * c,  // Kd, Ks
                          0.01f * c, 0.02f * c, 0.03f * c, n};  // E, n
  const float dirs[kSumLights][3] = {{0.2f, 0.9f, 0.4f}, {-0.7f, 0.3f, 0.6f}, {0.5f, -0.5f, 0.7f}};
  for (const auto& l : dirs) {
    p.insert(p.end(), {l[0], l[1], l[2], 0.9f * c, 0.8f * c, 0.7f * c, 0.5f * c, 0.5f * c, 0.5f * c});
  }
  return p;
}

Eigen::Vector3d unit_of(const float* p) { return Eigen::Vector3d(p[0], p[1], p[2]).normalized(); }

InputSet sum_set(std::string name, std::vector<float> params, NormalRule rule) {
  return {std::move(name), params, [params, rule](Rng& rng, float* in) {
            store(in, rule(rng, unit_of(params.data() + kSumLight0), unit_of(params.data())));
          }};
}

// The direct-illumination scene around o: eye o + (0, 0, 5), light 0 at o + s0 (the others
// at fixed places), colours scaled by `colour`, attenuation k.
std::vector<float> direct_params(int lights, const Eigen::Vector3d& o, const Eigen::Vector3d& s0,
                                 double colour, float n, std::array<float, 3> k) {
  const float c = static_cast<float>(colour);
  std::vector<float> p;
  auto add = [&p](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) p.push_back(static_cast<float>(v[i]));
  };
  add(o + Eigen::Vector3d(0, 0, 5));
  p.insert(p.end(), {0.1f * c, 0.1f * c, 0.1f * c, 0.6f * c, 0.5f * c, 0.4f * c,
                     0.3f * c, 0.3f * c, 0.3f * c, 0.01f * c, 0.02f * c, 0.03f * c, n,
                     0.2f * c, 0.2f * c, 0.2f * c});
  const Eigen::Vector3d others[2] = {{-3, 1, 2}, {1, -2, 3}};
  for (int i = 0; i < lights; ++i) {
    add(o + (i == 0 ? s0 : others[i - 1]));
    p.insert(p.end(), {0.05f * c, 0.05f * c, 0.05f * c, 0.9f * c, 0.8f * c, 0.7f * c,
                       0.5f * c, 0.5f * c, 0.5f * c, k[0], k[1], k[2]});
  }
  return p;
}

// P = o + a point in [−1, 1]³ (or within `near` of light 0 when near > 0), N by the rule.
InputSet direct_set(std::string name, std::vector<float> params, const Eigen::Vector3d& o,
                    NormalRule rule, double near_lo = 0, double near_hi = 0) {
  return {std::move(name), params, [=](Rng& rng, float* in) {
            const Eigen::Vector3d S(params[kLight0], params[kLight0 + 1], params[kLight0 + 2]);
            const Eigen::Vector3d eye(params[0], params[1], params[2]);
            Eigen::Vector3d P =
                near_hi > 0 ? Eigen::Vector3d(S + std::pow(10.0, rng.uniform(near_lo, near_hi)) * random_unit(rng))
                            : Eigen::Vector3d(o + Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                                  rng.uniform(-1, 1)));
            store(in, P);
            const Eigen::Vector3d Pf(in[0], in[1], in[2]);
            store(in + 3, rule(rng, (S - Pf).normalized(), (eye - Pf).normalized()));
          }};
}

std::vector<InputSet> direct_sets(int lights) {
  const Eigen::Vector3d zero(0, 0, 0), s0(2, 3, 4);
  const std::array<float, 3> k = {1.0f, 0.05f, 0.01f};
  auto params = [&](const Eigen::Vector3d& o, double colour = 1, float n = 32,
                    std::array<float, 3> kk = {1.0f, 0.05f, 0.01f}, Eigen::Vector3d s = {2, 3, 4}) {
    return direct_params(lights, o, s, colour, n, kk);
  };
  std::vector<InputSet> sets;
  sets.push_back(direct_set("random", params(zero), zero, random_normal()));
  sets.push_back(direct_set("grazing N·L -> 0+ ([1e-7, 1e-2])", params(zero), zero, at_cos(-7, -2, 1)));
  sets.push_back({"N·L exactly 0 (light in the tangent plane)", params(zero, 1, 32, k, {2, 3, 0}),
                  [](Rng& rng, float* in) {
                    in[0] = float(rng.uniform(-1, 1)), in[1] = float(rng.uniform(-1, 1)), in[2] = 0;
                    in[3] = in[4] = 0, in[5] = 1;
                  }});
  sets.push_back(direct_set("slightly negative N·L ([-1e-2, -1e-7])", params(zero), zero, at_cos(-7, -2, -1)));
  sets.push_back(direct_set("back-facing light", params(zero), zero, at_cos(-1, 0, -1)));
  for (float n : {1.0f, 1e3f, 1e4f, 1e5f})
    sets.push_back(direct_set("n=" + std::to_string(int(n)) + ", N·H -> 1", params(zero, 1, n), zero,
                              near_halfway()));
  sets.push_back(direct_set("denormal colours (K, I ~ 1e-20)", params(zero, 1e-20), zero, random_normal()));
  sets.push_back(direct_set("near-overflow colours (K, I ~ 1e19)", params(zero, 1e19), zero, random_normal()));
  for (double off : {1e4, 1e7}) {
    const Eigen::Vector3d o = off * Eigen::Vector3d(0.48, -0.6, 0.64);
    sets.push_back(direct_set("offset " + std::to_string(int(std::log10(off))) + " decades", params(o), o,
                              random_normal()));
  }
  sets.push_back(direct_set("light near the point d -> 0 ([1e-6, 1e-3])", params(zero), zero, random_normal(), -6, -3));
  sets.push_back(direct_set("d = 1e10 (light far away)", params(zero, 1, 32, {0, 0, 1e-20f}, {6e9, 0, 8e9}), zero,
                            random_normal()));
  sets.push_back(direct_set("k0 = 0, d -> 0", params(zero, 1, 32, {0, 0.25f, 0.0625f}), zero, random_normal(), -6, -3));
  sets.push_back({"nan_inf_inputs", params(zero), [](Rng& rng, float* in) { store_nan_or_inf(rng, in, 6); }});
  return sets;
}

std::vector<InputSet> sum_sets() {
  std::vector<InputSet> sets;
  sets.push_back(sum_set("random", sum_params(1, 32), random_normal()));
  sets.push_back(sum_set("grazing N·L -> 0+ ([1e-7, 1e-2])", sum_params(1, 32), at_cos(-7, -2, 1)));
  {  // light 0 along x, N in the yz plane: N·L = 0 exactly.
    std::vector<float> p = sum_params(1, 32);
    p[kSumLight0] = 1, p[kSumLight0 + 1] = p[kSumLight0 + 2] = 0;
    sets.push_back({"N·L exactly 0 (axis-aligned)", p, [](Rng& rng, float* in) {
                      const double a = rng.uniform(0, 6.283185307179586);
                      in[0] = 0, in[1] = float(std::cos(a)), in[2] = float(std::sin(a));
                    }});
  }
  sets.push_back(sum_set("slightly negative N·L ([-1e-2, -1e-7])", sum_params(1, 32), at_cos(-7, -2, -1)));
  sets.push_back(sum_set("back-facing light", sum_params(1, 32), at_cos(-1, 0, -1)));
  for (float n : {1.0f, 1e3f, 1e4f, 1e5f})
    sets.push_back(sum_set("n=" + std::to_string(int(n)) + ", N·H -> 1", sum_params(1, n), near_halfway()));
  sets.push_back(sum_set("denormal colours (K, I ~ 1e-20)", sum_params(1e-20, 32), random_normal()));
  sets.push_back(sum_set("near-overflow colours (K, I ~ 1e19)", sum_params(1e19, 32), random_normal()));
  sets.push_back(nan_inf_set(3, sum_params(1, 32)));
  return sets;
}

// Cook–Torrance: V within 60° of N; H near N by 1 − cos in [10^lo, 10^hi]; L = V mirrored
// about H (so N·L > 0).
auto ct_near_peak(double lo, double hi) {
  return [=](Rng& rng, float* in) {
    const Eigen::Vector3d N = random_unit(rng);
    const Eigen::Vector3d V = at_angle(rng, N, rng.uniform(0, 1.0471975511965976));
    const Eigen::Vector3d H = at_angle(rng, N, std::acos(1 - std::pow(10.0, rng.uniform(lo, hi))));
    store(in, N), store(in + 3, 2 * V.dot(H) * H - V), store(in + 6, V);
  };
}
void ct_random(Rng& rng, float* in) {
  const Eigen::Vector3d N = random_unit(rng);
  store(in, N), store(in + 3, at_angle(rng, N, std::acos(rng.uniform(0.01, 1))));
  store(in + 6, at_angle(rng, N, std::acos(rng.uniform(0.01, 1))));
}
// Grazing: V at N·V = c, L = its mirror image about N, so H = N and V·H = N·V = c.
auto ct_grazing(double lo, double hi) {
  return [=](Rng& rng, float* in) {
    const Eigen::Vector3d N = random_unit(rng);
    const Eigen::Vector3d V = at_angle(rng, N, std::acos(std::pow(10.0, rng.uniform(lo, hi))));
    store(in, N), store(in + 3, 2 * V.dot(N) * N - V), store(in + 6, V);
  };
}

std::vector<InputSet> ct_sets() {
  // params: roughness, GGX?, exact Fresnel?, F0.
  auto p = [](float r, float ggx, float exact) {
    return std::vector<float>{r, ggx, exact, 0.04f, 0.5f, 0.9f};
  };
  std::vector<InputSet> sets;
  const char* names[4] = {"Beckmann, Schlick", "Beckmann, exact F", "GGX, Schlick", "GGX, exact F"};
  for (int k = 0; k < 4; ++k) {
    const float ggx = float(k / 2), exact = float(k % 2);
    sets.push_back({std::string("random roughness=0.3 ") + names[k], p(0.3f, ggx, exact), ct_random});
    sets.push_back({std::string("roughness -> 0 (1e-3), N·H -> 1 ") + names[k], p(1e-3f, ggx, exact),
                    ct_near_peak(-8, -5)});
  }
  sets.push_back({"roughness = 1 Beckmann, exact F", p(1, 0, 1), ct_random});
  sets.push_back({"roughness = 1 GGX, Schlick", p(1, 1, 0), ct_random});
  sets.push_back({"Fresnel at grazing (V·H = N·V in [1e-5, 1e-2]) Beckmann, exact F", p(0.3f, 0, 1),
                  ct_grazing(-5, -2)});
  sets.push_back({"Fresnel at grazing (V·H = N·V in [1e-5, 1e-2]) GGX, Schlick", p(0.3f, 1, 0),
                  ct_grazing(-5, -2)});
  sets.push_back(nan_inf_set(9, p(0.3f, 1, 1)));
  return sets;
}

// The lighting equation's condition number: its specular power xⁿ has relative condition n
// in x = N·H (every other term is bounded by a small multiple of 1), so κ = max(1, n).
double sum_condition(const float*, const float* p) { return std::max(1.0, double(p[12])); }
double direct_condition(const float*, const float* p) { return std::max(1.0, double(p[15])); }

// The whole factor's condition number, the largest of its parts' (inputs normalised first):
// - H = (L + V)/|L + V| as L → −V (the Fresnel at grazing: V·H = |L + V|/2 → 0): relative
//   perturbations u of L and V move L + V by up to 2u, V·H (and G ∝ 1/(V·H)) by 4u/|L + V|²
//   relative: κ = 4/|L + V|²;
// - D near its peak as written by the lecture: Beckmann's tan²α = (1 − c²)/c² cancels as
//   c = N·H → 1, and exp(−tan²α/m²) multiplies that by tan²α/m²: κ = 2/(m²c²); GGX's bracket
//   t = c²(α² − 1) + 1 cancels to t ≈ α² + sin²α, and D ∝ 1/t²: κ = 2/t.
// At least 1.
double cook_torrance_condition(const float* in, const float* p) {
  const Eigen::Vector3d N = Eigen::Vector3d(in[0], in[1], in[2]).normalized();
  const Eigen::Vector3d L = Eigen::Vector3d(in[3], in[4], in[5]).normalized();
  const Eigen::Vector3d V = Eigen::Vector3d(in[6], in[7], in[8]).normalized();
  const Eigen::Vector3d sum = L + V;
  double kappa = 4 / sum.squaredNorm();
  const double c = N.dot(sum.normalized()), m2 = double(p[0]) * double(p[0]);
  if (p[1] != 0)
    kappa = std::max(kappa, 2 / std::abs(c * c * (m2 - 1) + 1));
  else
    kappa = std::max(kappa, 2 / (m2 * c * c));
  // An exact cancellation is infinitely ill-conditioned (κ capped at 1e300); NaN inputs: 1.
  if (std::isnan(kappa)) return 1.0;
  return std::clamp(kappa, 1.0, 1e300);
}

}  // namespace

std::vector<FormulaDef> illumination_formulas() {
  std::vector<FormulaDef> out;
  {
    auto d = define<MultiLightSum>(
        "multi_light_sum", "Multiple Light Sources with emission: E + Σᵢ{Kd⊗Id,ᵢ max(N·Lᵢ, 0) + Ks⊗Is,ᵢ (N·H)ⁿ}",
        3, 3, "N; V, Kd, Ks, E, n, 3 directional lights (L, Id, Is)", "I (RGB)");
    d.condition = sum_condition;
#if SHADEPROOF_HAVE_FAST
    d.fast.point = fast_multi_light_sum;
#endif
    d.sets = sum_sets();
    out.push_back(std::move(d));
  }
  {
    auto d = define<DirectIllumination<1>>(
        "direct_illumination_1_light",
        "Direct Illumination Model: E + Ka⊗Ia + f_att(d){Ka⊗Ia,₁ + Kd⊗Id,₁ max(N·L, 0) + Ks⊗Is,₁ (N·H)ⁿ}",
        6, 3, "P, N; eye, Ka, Kd, Ks, E, n, Ia, a point light (S, Ia, Id, Is, k0, k1, k2)", "I (RGB)");
    d.condition = direct_condition;
#if SHADEPROOF_HAVE_FAST
    d.fast.point = fast_direct<1>;
#endif
    d.sets = direct_sets(1);
    out.push_back(std::move(d));
  }
  {
    auto d = define<DirectIllumination<3>>(
        "direct_illumination_3_lights",
        "Direct Illumination Model: E + Ka⊗Ia + Σᵢ f_att(dᵢ){Ka⊗Ia,ᵢ + Kd⊗Id,ᵢ max(N·Lᵢ, 0) + Ks⊗Is,ᵢ (N·H)ⁿ}",
        6, 3, "P, N; eye, Ka, Kd, Ks, E, n, Ia, 3 point lights (S, Ia, Id, Is, k0, k1, k2)", "I (RGB)");
    d.condition = direct_condition;
#if SHADEPROOF_HAVE_FAST
    d.fast.point = fast_direct<3>;
#endif
    d.sets = direct_sets(3);
    out.push_back(std::move(d));
  }
  {
    auto d = define<CookTorrance>("cook_torrance", "Cook–Torrance: D·G·F/(4(N·L)(N·V))·(N·L)", 9, 3,
                                  "N, L, V; roughness, distribution, Fresnel form, F0 (RGB)",
                                  "factor (RGB)");
    d.condition = cook_torrance_condition;
#if SHADEPROOF_HAVE_FAST
    d.fast.point = fast_cook_torrance;
#endif
    d.sets = ct_sets();
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace shadeproof::formulas_report::detail
