// Helpers for the catalogue's input sets and evaluation templates.
#pragma once

#include "catalogue.hpp"

#include "shadeproof/formulas/vectors.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include <cmath>
#include <limits>

// The hooks' names (hooks::Formula) label the catalogue's fast forms; shadeproof::testing
// compiles the catalogue with the names alone (SHADEPROOF_CATALOGUE_HOOK_NAMES), never
// calling the fast path.
#if SHADEPROOF_HAVE_FAST || SHADEPROOF_CATALOGUE_HOOK_NAMES
#include "shadeproof/fast/test_hooks.hpp"
#endif

namespace shadeproof::formulas_report::detail {

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
inline constexpr float kInf = std::numeric_limits<float>::infinity();

template <class S>
formulas::Vec3<S> vec(const S* p) {
  return formulas::Vec3<S>(p[0], p[1], p[2]);
}

template <class S>
void put(S* out, const formulas::Vec3<S>& v) {
  out[0] = v.x(), out[1] = v.y(), out[2] = v.z();
}

// A uniformly distributed unit direction (rejection from the cube; seeded, replayable).
inline Eigen::Vector3d random_unit(Rng& rng) {
  for (;;) {
    const Eigen::Vector3d v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double n2 = v.squaredNorm();
    if (n2 > 1e-4 && n2 <= 1) return v / std::sqrt(n2);
  }
}

// A unit vector at angle θ from the unit n, in a random plane through n.
inline Eigen::Vector3d at_angle(Rng& rng, const Eigen::Vector3d& n, double theta) {
  Eigen::Vector3d t = random_unit(rng).cross(n);
  while (t.squaredNorm() < 1e-6) t = random_unit(rng).cross(n);
  t.normalize();
  return std::cos(theta) * n + std::sin(theta) * t;
}

// Stores v rounded to float: inputs are floats, so every variant sees the same exact values.
inline void store(float* out, const Eigen::Vector3d& v) {
  out[0] = static_cast<float>(v.x()), out[1] = static_cast<float>(v.y()),
  out[2] = static_cast<float>(v.z());
}

inline void store_nan_or_inf(Rng& rng, float* in, int count) {
  for (int i = 0; i < count; ++i) in[i] = static_cast<float>(rng.uniform(-1, 1));
  const int k = static_cast<int>(rng.uniform() * count) % count;
  const double pick = rng.uniform();
  in[k] = pick < 0.5 ? kNaN : (pick < 0.75 ? kInf : -kInf);
}

// a · b of two float 3-vectors in double: each product exact, the sum within 2 ulp of double.
inline double dot_double(const float* a, const float* b) {
  return double(a[0]) * double(b[0]) + double(a[1]) * double(b[1]) + double(a[2]) * double(b[2]);
}

template <class Hook>
int hook_id(Hook h) {
  return static_cast<int>(h);
}

// The input set of NaN and ±inf inputs (one input of each point replaced).
inline InputSet nan_inf_set(int inputs, std::vector<float> params = {}) {
  return {"nan_inf_inputs", std::move(params),
          [inputs](Rng& rng, float* in) { store_nan_or_inf(rng, in, inputs); }};
}

std::vector<FormulaDef> geometry_formulas();
std::vector<FormulaDef> shading_formulas();
std::vector<FormulaDef> microfacet_formulas();
Contract contract_for(const std::string& name);
std::vector<FormulaDef> normal_formulas();
std::vector<FormulaDef> illumination_formulas();
std::vector<FormulaDef> interpolation_formulas();

}  // namespace shadeproof::formulas_report::detail

namespace shadeproof::formulas_report::detail {

// A FormulaDef whose three evaluations are F::eval<float>, <double>, <mpfr_float>.
template <class F>
FormulaDef define(std::string name, std::string lecture, int inputs, int outputs,
                  std::string input_doc, std::string output_doc) {
  FormulaDef d;
  d.name = std::move(name), d.lecture = std::move(lecture);
  d.inputs = inputs, d.outputs = outputs;
  d.input_doc = std::move(input_doc), d.output_doc = std::move(output_doc);
  d.f32 = &F::template eval<float>;
  d.f64 = &F::template eval<double>;
  d.mp = &F::template eval<mpfr_float>;
  return d;
}

}  // namespace shadeproof::formulas_report::detail
