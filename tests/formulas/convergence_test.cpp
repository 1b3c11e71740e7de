// Precision convergence: every formula evaluated with mpfr_float at p and at 2p bits on the
// same seeded inputs agrees to at least p − 8 bits, for p = 64, 113, 256.
//
// The error measure is normwise relative with a floor: for a result with components r_i
// (one for scalars, three for vectors and colours) evaluated at p and 2p,
//   max_i |r_i(p) − r_i(2p)| / max(max_i |r_i(2p)|, floor) ≤ 2^−(p−8).
// floor = 1 for results built from unit vectors by sums and differences (dot products,
// R, T, normals, H: a component near 0 comes from cancellation, and its error is relative
// to the unit scale of the operands); floor = 2^−10 for the rest (powers, D, F, G,
// attenuation, colours: products and quotients of well-scaled factors, where the relative
// error itself is what p bounds). Inputs stay where the formula is well conditioned
// (stated per case): near TIR or for huge exponents the problem itself amplifies errors.
#include "shadeproof/formulas/formulas.hpp"
#include "test_support.hpp"

#include <functional>
#include <string>
#include <vector>

namespace shadeproof::formulas::testing {
namespace {

using R = mpfr_float;
using Values = std::vector<R>;

Values flat(const Vec3<R>& v) { return {v.x(), v.y(), v.z()}; }

struct Case {
  std::string name;
  double floor;
  // Draws the doubles of one input from the seeded stream; evaluates at the precision in scope.
  std::function<std::vector<double>(Inputs&)> draw;
  std::function<Values(const std::vector<double>&)> evaluate;
};

Vec3<R> v3(const std::vector<double>& x, std::size_t i) {
  return Vec3<R>(R(x[i]), R(x[i + 1]), R(x[i + 2]));
}
void push(std::vector<double>& out, const Eigen::Vector3d& v) {
  out.insert(out.end(), {v.x(), v.y(), v.z()});
}
// Unit vectors are normalised in the precision under test (so that they are unit there).
std::vector<double> directions(Inputs& in, int count, double zmin = 0.05) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) push(out, in.hemisphere(zmin));
  return out;
}
Vec3<R> u3(const std::vector<double>& x, std::size_t i) { return normalize(v3(x, i)); }

std::vector<Case> cases() {
  const auto dirs = [](int n) { return [n](Inputs& in) { return directions(in, n); }; };
  std::vector<Case> c;
  c.push_back({"dot", 1, dirs(2), [](const auto& x) { return Values{dot(u3(x, 0), u3(x, 3))}; }});
  c.push_back({"cross", 1, dirs(2), [](const auto& x) { return flat(cross(u3(x, 0), u3(x, 3))); }});
  c.push_back({"hadamard", 0x1p-10, dirs(2),
               [](const auto& x) { return flat(hadamard(v3(x, 0), v3(x, 3))); }});
  c.push_back({"length", 0x1p-10, dirs(1), [](const auto& x) { return Values{length(v3(x, 0))}; }});
  c.push_back({"face_normal", 1, dirs(3),
               [](const auto& x) { return flat(face_normal(v3(x, 0), v3(x, 3), v3(x, 6))); }});
  c.push_back({"vertex_normal", 1, dirs(3), [](const auto& x) {
                 const std::vector<Vec3<R>> n{u3(x, 0), u3(x, 3), u3(x, 6)};
                 return flat(vertex_normal<R>(n));
               }});
  c.push_back({"sphere_normal", 1, dirs(2), [](const auto& x) {
                 return flat(sphere_normal(v3(x, 0), v3(x, 3), R(3)));
               }});
  c.push_back({"reflect", 1, dirs(2), [](const auto& x) { return flat(reflect(u3(x, 0), u3(x, 3))); }});
  c.push_back({"reflect_via_s", 1, dirs(2),
               [](const auto& x) { return flat(reflect_via_s(u3(x, 0), u3(x, 3))); }});
  // η ∈ [1.1, 2.5]: entering the denser medium, never near TIR.
  c.push_back({"refract", 1,
               [](Inputs& in) {
                 auto x = directions(in, 2);
                 x.push_back(in.uniform(1.1, 2.5));
                 return x;
               },
               [](const auto& x) {
                 const auto r = refract(u3(x, 0), u3(x, 3), R(x[6]));
                 Values v = flat(r.T);
                 v.push_back(r.cos_theta_t);
                 return v;
               }});
  c.push_back({"lambert", 1, dirs(2), [](const auto& x) { return Values{lambert(u3(x, 0), u3(x, 3))}; }});
  c.push_back({"diffuse", 0x1p-10, dirs(4), [](const auto& x) {
                 return flat(diffuse(v3(x, 0), v3(x, 3), u3(x, 6), u3(x, 9)));
               }});
  c.push_back({"ambient", 0x1p-10, dirs(2), [](const auto& x) { return flat(ambient(v3(x, 0), v3(x, 3))); }});
  // Exponents n ∈ [0, 16] and V·R ≥ 0.5: the power multiplies the relative error by n.
  const auto near_pair = [](Inputs& in) {
    std::vector<double> x;
    push(x, Eigen::Vector3d(0, 0, 1));
    push(x, in.hemisphere(0.5));
    x.push_back(in.uniform(0, 16));
    return x;
  };
  c.push_back({"phong_specular", 0x1p-10, near_pair,
               [](const auto& x) { return Values{phong_specular(u3(x, 0), u3(x, 3), R(x[6]))}; }});
  c.push_back({"blinn_specular", 0x1p-10, near_pair,
               [](const auto& x) { return Values{blinn_specular(u3(x, 0), u3(x, 3), R(x[6]))}; }});
  c.push_back({"blinn_halfway", 1, dirs(2), [](const auto& x) { return flat(blinn_halfway(u3(x, 0), u3(x, 3))); }});
  c.push_back({"specular", 0x1p-10,
               [](Inputs& in) {
                 auto x = directions(in, 2);
                 x.push_back(in.uniform(0, 1));
                 return x;
               },
               [](const auto& x) { return flat(specular(v3(x, 0), v3(x, 3), R(x[6]))); }});
  c.push_back({"power", 0x1p-10, [](Inputs& in) { return std::vector<double>{in.uniform(0.5, 1), in.uniform(0, 16)}; },
               [](const auto& x) { return Values{power(R(x[0]), R(x[1]))}; }});
  // d ∈ [0.1, 100], k_i ∈ [0.1, 1].
  const auto dk = [](Inputs& in) {
    return std::vector<double>{in.uniform(0.1, 100), in.uniform(0.1, 1), in.uniform(0.1, 1), in.uniform(0.1, 1)};
  };
  c.push_back({"attenuation_inverse_square", 0x1p-10, dk,
               [](const auto& x) { return Values{attenuation_inverse_square(R(x[0]))}; }});
  c.push_back({"attenuation_polynomial", 0x1p-10, dk, [](const auto& x) {
                 return Values{attenuation_polynomial(R(x[0]), R(x[1]), R(x[2]), R(x[3]))};
               }});
  c.push_back({"attenuation_clamped", 0x1p-10, dk, [](const auto& x) {
                 return Values{attenuation_clamped(R(x[0]), R(x[1]), R(x[2]), R(x[3]))};
               }});
  // N·H ∈ [0.6, 1], roughness ∈ [0.3, 1]: tan²α/m² ≤ 20, so exp's argument stays small.
  const auto dist = [](Inputs& in) { return std::vector<double>{in.uniform(0.6, 1), in.uniform(0.3, 1)}; };
  c.push_back({"beckmann_D", 0x1p-10, dist, [](const auto& x) { return Values{beckmann_D(R(x[0]), R(x[1]))}; }});
  c.push_back({"ggx_D", 0x1p-10, dist, [](const auto& x) { return Values{ggx_D(R(x[0]), R(x[1]))}; }});
  c.push_back({"cook_torrance_G", 0x1p-10,
               [](Inputs& in) {
                 return std::vector<double>{in.uniform(0.5, 1), in.uniform(0.1, 1), in.uniform(0.1, 1), in.uniform(0.5, 1)};
               },
               [](const auto& x) { return Values{cook_torrance_G(R(x[0]), R(x[1]), R(x[2]), R(x[3]))}; }});
  const auto fc = [](Inputs& in) { return std::vector<double>{in.uniform(0.01, 0.95), in.uniform(0.05, 1)}; };
  c.push_back({"fresnel_schlick", 0x1p-10, fc, [](const auto& x) { return Values{fresnel_schlick(R(x[0]), R(x[1]))}; }});
  c.push_back({"eta_from_f0", 0x1p-10, fc, [](const auto& x) { return Values{eta_from_f0(R(x[0]))}; }});
  c.push_back({"fresnel_exact", 0x1p-10, fc,
               [](const auto& x) { return Values{fresnel_exact(eta_from_f0(R(x[0])), R(x[1]))}; }});
  for (const auto distribution : {model::Distribution::beckmann, model::Distribution::ggx}) {
    for (const auto fresnel : {model::FresnelForm::schlick, model::FresnelForm::exact}) {
      c.push_back({"cook_torrance_specular", 0x1p-10,
                   [](Inputs& in) {
                     std::vector<double> x;
                     push(x, in.hemisphere(0.3));
                     push(x, in.hemisphere(0.3));
                     x.insert(x.end(), {in.uniform(0.3, 1), in.uniform(0.01, 0.9),
                                        in.uniform(0.01, 0.9), in.uniform(0.01, 0.9)});
                     return x;
                   },
                   [=](const auto& x) {
                     const CookTorranceParams<R> p{R(x[6]), distribution, fresnel, v3(x, 7)};
                     return flat(cook_torrance_specular(Vec3<R>(R(0), R(0), R(1)), u3(x, 0), u3(x, 3), p));
                   }});
    }
  }
  for (const auto specular_model : {model::SpecularModel::phong, model::SpecularModel::blinn,
                                    model::SpecularModel::cook_torrance}) {
    c.push_back({"direct_illumination", 0x1p-10,
                 [](Inputs& in) {
                   std::vector<double> x;
                   for (int i = 0; i < 3; ++i) push(x, in.hemisphere(0.5));  // V, L1, L2
                   for (int i = 0; i < 11; ++i) x.push_back(in.uniform(0, 1));
                   x.push_back(in.uniform(0, 16));
                   return x;
                 },
                 [=](const auto& x) {
                   const Vec3<R> N(R(0), R(0), R(1));
                   const Vec3<R> k1 = v3(x, 9), k2 = v3(x, 12);
                   const MaterialTerms<R> m{k1, k2, k1, Vec3<R>(k2 / R(8)), R(x[17]), specular_model,
                                            CookTorranceParams<R>{R(0.5), model::Distribution::beckmann,
                                                                  model::FresnelForm::exact, Vec3<R>(k1 / R(2))}};
                   const std::vector<LightAtPoint<R>> lights{{u3(x, 3), R(x[15]), k2, k1, k2},
                                                             {u3(x, 6), R(x[16]), k1, k2, k1}};
                   return flat(direct_illumination(m, k2, N, u3(x, 0), lights));
                 }});
  }
  c.push_back({"gouraud_scanline", 0x1p-10,
               [](Inputs& in) {
                 return std::vector<double>{in.uniform(0, 1), in.uniform(0, 1), in.uniform(0, 1),
                                            in.uniform(0, 2), in.uniform(6, 8), in.uniform(3, 5),
                                            in.uniform(-10, 0), in.uniform(10, 20)};
               },
               [](const auto& x) {
                 const R Ia = gouraud_scanline_a(R(x[0]), R(x[1]), R(x[3]), R(x[4]), R(x[5]));
                 const R Ib = gouraud_scanline_b(R(x[0]), R(x[2]), R(x[3]), R(x[4]), R(x[5]));
                 return Values{Ia, Ib, gouraud_scanline_p(Ia, Ib, R(x[6]), R(x[7]), R(x[6] / 2 + x[7] / 2))};
               }});
  c.push_back({"barycentric_perspective_phong", 1,
               [](Inputs& in) {
                 auto x = directions(in, 3);
                 x.insert(x.end(), {in.uniform(0.1, 1), in.uniform(0.1, 1), in.uniform(0.1, 1),
                                    in.uniform(1, 10), in.uniform(1, 10), in.uniform(1, 10)});
                 return x;
               },
               [](const auto& x) {
                 const R s = R(x[9]) + R(x[10]) + R(x[11]);
                 const auto w = perspective_weights(R(x[9] / s), R(x[10] / s), R(x[11] / s), R(x[12]), R(x[13]), R(x[14]));
                 Values v = flat(phong_normal(w[0], w[1], w[2], u3(x, 0), u3(x, 3), u3(x, 6)));
                 v.insert(v.end(), w.begin(), w.end());
                 v.push_back(barycentric_affine(w[0], w[1], w[2], R(x[0]), R(x[1]), R(x[2])));
                 v.push_back(lerp(R(x[0]), R(x[1]), w[0]));
                 return v;
               }});
  c.push_back({"sky", 1, [](Inputs& in) { return directions(in, 1, 0.05); }, [](const auto& x) {
                 model::Environment env;
                 env.kind = model::EnvironmentKind::sky;
                 return flat(environment(v3(x, 0), env));
               }});
  return c;
}

// The normwise relative difference of p and 2p results, in bits of agreement.
double agreeing_bits(const Values& at_p, const Values& at_2p, double floor_value) {
  using std::abs;
  using std::log2;
  R err(0), scale_value(floor_value);
  for (std::size_t i = 0; i < at_p.size(); ++i) {
    const R d = abs(R(at_p[i] - at_2p[i]));
    if (d > err) err = d;
    if (abs(at_2p[i]) > scale_value) scale_value = abs(at_2p[i]);
  }
  if (err == 0) return 1e9;
  return -static_cast<double>(log2(R(err / scale_value)));
}

TEST(PrecisionConvergence, EveryFormulaAgreesToPMinus8BitsBetweenPAnd2P) {
  constexpr int kSamples = 40;
  for (const int p : {64, 113, 256}) {
    for (const Case& c : cases()) {
      Inputs draw_in(0x5eed0100);
      std::vector<std::vector<double>> inputs;
      for (int i = 0; i < kSamples; ++i) inputs.push_back(c.draw(draw_in));
      std::vector<Values> at_p;
      {
        const MpfrPrecision scope(p);
        for (const auto& x : inputs) at_p.push_back(c.evaluate(x));
      }
      const MpfrPrecision scope(2 * p);
      double worst = 1e9;
      for (int i = 0; i < kSamples; ++i) {
        const Values at_2p = c.evaluate(inputs[i]);
        ASSERT_EQ(at_2p.size(), at_p[i].size());
        const double bits = agreeing_bits(at_p[i], at_2p, c.floor);
        if (bits < worst) worst = bits;
        EXPECT_GE(bits, p - 8) << c.name << " at p = " << p << ", sample " << i;
      }
      // The two evaluations really ran at different precisions (exact formulas aside).
      if (c.name == "dot" || c.name == "beckmann_D" || c.name == "direct_illumination") {
        EXPECT_LT(worst, p + 8) << c.name << " at p = " << p;
      }
    }
  }
}

}  // namespace
}  // namespace shadeproof::formulas::testing
