// The catalogue's vertex and sphere normals: the lecture's n = Σnᵢ/|Σnᵢ| at the centre of a
// fan of four triangles, with each weighting of the scene format (average, area, angle), and
// the sphere's n = (p − c)/r.
#include "inputs.hpp"

#include "world.hpp"  // reference/render: the reference's own vertex_normals<S>

#include "shadeproof/formulas/normals.hpp"

namespace shadeproof::formulas_report::detail {
namespace {

namespace f = shadeproof::formulas;

constexpr int kFan = 4;                   // neighbours q0 … q3 of the vertex p
constexpr int kFanInputs = 3 * (1 + kFan);  // p, q0, …, q3

// The fan: triangles (p, q_i, q_{i+1 mod 4}), counter-clockwise around p. Object-space
// positions only group vertices by value: here they are the vertex indices, all distinct
// (so that NaN inputs never enter a comparison).
const model::Mesh& fan_mesh() {
  static const model::Mesh mesh = [] {
    model::Mesh m;
    for (int v = 0; v <= kFan; ++v) m.positions.emplace_back(double(v), 0.0, 0.0);
    for (std::uint32_t i = 0; i < kFan; ++i)
      m.triangles.push_back({0u, 1 + i, 1 + (i + 1) % kFan});
    return m;
  }();
  return mesh;
}

template <model::VertexWeighting kW>
struct VertexNormal {  // in: p, q0, q1, q2, q3
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    std::vector<f::Vec3<S>> world;
    for (int v = 0; v <= kFan; ++v) world.push_back(vec(in + 3 * v));
    put(out, reference::vertex_normals<S>(fan_mesh(), world, kW)[0]);
  }
};

struct SphereNormal {  // in: p, c, r
  template <class S>
  static void eval(const S* in, const S*, S* out) {
    put(out, f::sphere_normal(vec(in), vec(in + 3), in[6]));
  }
};

// A fan around p on a gently curved surface: q_i at angle iπ/2 (jittered) in the tangent
// plane of a random n, distance in [0.5, 1.5], height in [−0.3, 0.3]; all offset by o.
void random_fan(Rng& rng, float* in, const Eigen::Vector3d& o) {
  const Eigen::Vector3d n = random_unit(rng);
  Eigen::Vector3d t1 = random_unit(rng).cross(n);
  while (t1.squaredNorm() < 1e-6) t1 = random_unit(rng).cross(n);
  t1.normalize();
  const Eigen::Vector3d t2 = n.cross(t1);
  const Eigen::Vector3d p = o + Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  store(in, p);
  for (int i = 0; i < kFan; ++i) {
    const double phi = i * 1.5707963267948966 + rng.uniform(-0.5, 0.5);
    const double r = rng.uniform(0.5, 1.5), h = rng.uniform(-0.3, 0.3);
    store(in + 3 + 3 * i, p + r * (std::cos(phi) * t1 + std::sin(phi) * t2) + h * n);
  }
}

std::vector<InputSet> fan_sets() {
  std::vector<InputSet> sets;
  sets.push_back({"random fan", {}, [](Rng& rng, float* in) { random_fan(rng, in, {0, 0, 0}); }});
  // q2 ≈ q0 and q3 ≈ q1: the fan folds back on itself, the face normals alternate between
  // ±(u × v) and their sum (the vertex normal before normalisation) nearly cancels.
  sets.push_back({"nearly cancelling normals (fan folded to 1e-4)", {}, [](Rng& rng, float* in) {
                    const Eigen::Vector3d p = random_unit(rng), u = random_unit(rng),
                                          v = random_unit(rng);
                    const double eps = std::pow(10.0, rng.uniform(-5, -3));
                    store(in, p), store(in + 3, p + u), store(in + 6, p + v);
                    store(in + 9, p + u + eps * random_unit(rng));
                    store(in + 12, p + v + eps * random_unit(rng));
                  }});
  sets.push_back({"sliver faces (q1 1e-4 off the edge p q0)", {}, [](Rng& rng, float* in) {
                    random_fan(rng, in, {0, 0, 0});
                    const Eigen::Vector3d p(in[0], in[1], in[2]), q0(in[3], in[4], in[5]);
                    store(in + 6, p + rng.uniform(0.2, 2) * (q0 - p) + 1e-4 * random_unit(rng));
                  }});
  sets.push_back({"needle faces (|q1 − q2| = 1e-5)", {}, [](Rng& rng, float* in) {
                    random_fan(rng, in, {0, 0, 0});
                    const Eigen::Vector3d q1(in[6], in[7], in[8]);
                    store(in + 9, q1 + 1e-5 * random_unit(rng));
                  }});
  for (double o : {1e4, 1e7})
    sets.push_back({"offset " + std::to_string(int(std::log10(o))) + " decades, size 1", {},
                    [o](Rng& rng, float* in) { random_fan(rng, in, o * random_unit(rng)); }});
  sets.push_back(nan_inf_set(kFanInputs));
  return sets;
}

// The vertex normal's condition number, the product of its parts' (in double, from the
// float inputs): the sum Σwᵢnᵢ cancels, κ_sum = Σ|wᵢnᵢ|/|Σwᵢnᵢ|; each face normal is a cross
// product of edges that cancels for slivers and needles, κ_cross = |a||b|/|a × b|; with angle
// weights, θ = acos(û·v̂) amplifies the relative error of its argument x by
// κ_acos = |x|/(√(1 − x²)·θ), large as θ → 0. At least 1 (NaN inputs: 1).
double vertex_condition(const float* in, const float*, model::VertexWeighting w) {
  const Eigen::Vector3d p(in[0], in[1], in[2]);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double abs_sum = 0, parts = 1;
  for (int i = 0; i < kFan; ++i) {
    const float* a = in + 3 + 3 * i;
    const float* b = in + 3 + 3 * ((i + 1) % kFan);
    const Eigen::Vector3d e1 = Eigen::Vector3d(a[0], a[1], a[2]) - p;
    const Eigen::Vector3d e2 = Eigen::Vector3d(b[0], b[1], b[2]) - p;
    const Eigen::Vector3d c = e1.cross(e2);
    const double len = c.norm();
    if (!(len > 0)) continue;
    parts = std::max(parts, e1.norm() * e2.norm() / len);
    double weight = 1;
    if (w == model::VertexWeighting::area) weight = len;
    if (w == model::VertexWeighting::angle) {
      const double x = e1.normalized().dot(e2.normalized());
      weight = std::atan2(len, e1.dot(e2));
      parts = std::max(parts, e1.norm() * e2.norm() / len * std::abs(x) / std::max(weight, 1e-300));
    }
    sum += weight * c / len;
    abs_sum += weight;
  }
  const double kappa = abs_sum / sum.norm() * parts;
  // An exact cancellation is infinitely ill-conditioned (κ capped at 1e300); NaN inputs: 1.
  if (std::isnan(kappa)) return 1.0;
  return std::clamp(kappa, 1.0, 1e300);
}

#if SHADEPROOF_HAVE_FAST
// The fast path's vertex normals are formed in double (normals.cpp) and rounded once to the
// kernels' float: the same rounding here.
template <model::VertexWeighting kW>
void fast_vertex_normal(int, int, const float* in, const float*, float* out) {
  std::vector<model::Vec3> world;
  for (int v = 0; v <= kFan; ++v) world.emplace_back(in[3 * v], in[3 * v + 1], in[3 * v + 2]);
  const model::Vec3 n = fast::hooks::vertex_normals(world, fan_mesh(), kW)[0];
  for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(n[k]);
}
#endif

template <model::VertexWeighting kW>
FormulaDef vertex_normal_def(const std::string& weighting, const std::string& lecture) {
  auto d = define<VertexNormal<kW>>("vertex_normal_" + weighting, lecture, kFanInputs, 3,
                                    "p, q0, q1, q2, q3 (the fan (p, q_i, q_i+1))", "n at p");
  d.condition = [](const float* in, const float* p) { return vertex_condition(in, p, kW); };
#if SHADEPROOF_HAVE_FAST
  d.fast.point = fast_vertex_normal<kW>;
#endif
  d.sets = fan_sets();
  return d;
}

}  // namespace

std::vector<FormulaDef> normal_formulas() {
  using W = model::VertexWeighting;
  std::vector<FormulaDef> out;
  out.push_back(vertex_normal_def<W::average>(
      "average", "Vertex Normal: n = Σnᵢ/|Σnᵢ|, nᵢ the unit face normals (average)"));
  out.push_back(vertex_normal_def<W::area>(
      "area", "Vertex Normal: n = Σnᵢ/|Σnᵢ|, nᵢ = (p1−p0)×(p2−p0) (area weighted)"));
  out.push_back(vertex_normal_def<W::angle>(
      "angle", "Vertex Normal: n = Σθᵢnᵢ/|Σθᵢnᵢ|, θᵢ the face's angle at the vertex"));
  {
    auto d = define<SphereNormal>("sphere_normal", "Normal to Sphere: n = (p − c)/r", 7, 3,
                                  "p, c, r", "n");
    // c random (offset from the origin and jittered by up to 1), or 0 when offset < 0.
    auto on_sphere = [](double offset, double rlo, double rhi) {
      return [=](Rng& rng, float* in) {
        const Eigen::Vector3d c =
            offset < 0 ? Eigen::Vector3d::Zero()
                       : Eigen::Vector3d(offset * random_unit(rng) +
                                         Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                         rng.uniform(-1, 1)));
        const double r = std::pow(10.0, rng.uniform(rlo, rhi));
        store(in, c + r * random_unit(rng)), store(in + 3, c);
        in[6] = static_cast<float>(r);
      };
    };
    d.sets.push_back({"random on the sphere (r in [0.1, 10])", {}, on_sphere(0, -1, 1)});
    d.sets.push_back({"offset 4 decades, r = 1", {}, on_sphere(1e4, 0, 0)});
    d.sets.push_back({"offset 7 decades, r = 1", {}, on_sphere(1e7, 0, 0)});
    d.sets.push_back({"tiny r in [1e-38, 1e-30]", {}, on_sphere(-1, -38, -30)});
    d.sets.push_back({"huge r in [1e30, 1e38]", {}, on_sphere(-1, 30, 38)});
    d.sets.push_back(nan_inf_set(7));
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace shadeproof::formulas_report::detail
