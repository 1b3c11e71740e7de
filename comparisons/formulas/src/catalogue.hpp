// The catalogue: each lecture formula as one evaluation template on the scalar type (calling
// reference/formulas, never restating it), its input sets (seeded random and named stiff
// cases), and how the fast path's hook expresses it, when it does.
#pragma once

#include "shadeproof/formulas/scalar.hpp"

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace shadeproof::formulas_report::detail {

using formulas::mpfr_float;

template <class S>
using Eval = void (*)(const S* in, const S* params, S* out);

// splitmix64 over a 64-bit generator: uniform doubles from 53 random bits, so that a set's
// points depend only on the seed (no library distribution in between).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

struct InputSet {
  std::string name;
  std::vector<float> params;
  std::function<void(Rng&, float* in)> point;  // writes one point's inputs
};

// The fast path's formulation through shadeproof/fast/test_hooks.hpp.
using PointFn = std::function<bool(const float* in, const float* params)>;
using AdaptFn =
    std::function<void(const float* in, const float* params, float* hook_in, float* hook_params)>;

// A hook formula's contract (its comment in fast/src/kernels-inl.h and its hooks::FormulaInfo)
// at one point of the catalogue: the bound in ulp, or NaN where the point is outside the
// contract's domain. `absolute`: ulp of 1 (2⁻²³) per output, else ulp of each output's exact
// value. Where the bound is a multiple of a condition number, `kappa` says which.
struct Contract {
  std::function<double(const float* in, const float* params, bool accurate)> bound;
  bool absolute = false;
  std::string kappa;  // "" or how κ is formed
};

struct FastForm {
  int hook = -1;  // hooks::Formula, -1: the hook has no such formula
  int hook_inputs = 0, hook_outputs = 0;
  // The hook's inputs and parameters from a point's inputs and the set's parameters.
  AdaptFn adapt;
  // Points where the hook follows another convention (e.g. R_v at TIR): not compared.
  PointFn excluded;
  // Instead of a hooks::Formula: evaluates one point through another entry of the hook
  // (hooks::shade, hooks::vertex_normals); target and mode as fast::Target, fast::Mode.
  std::function<void(int target, int mode, const float* in, const float* params, float* out)>
      point;
  Contract contract;  // no bound: the formula states no contract
  bool present() const { return hook >= 0 || static_cast<bool>(point); }
};

inline FastForm hooked(int hook, int inputs, int outputs, AdaptFn adapt, PointFn excluded) {
  FastForm f;
  f.hook = hook, f.hook_inputs = inputs, f.hook_outputs = outputs;
  f.adapt = std::move(adapt), f.excluded = std::move(excluded);
  return f;
}

struct FormulaDef {
  std::string name, lecture, input_doc, output_doc;
  int inputs = 0, outputs = 0;
  Eval<float> f32 = nullptr;
  Eval<double> f64 = nullptr;
  Eval<mpfr_float> mp = nullptr;
  // κ ≥ 1 at a point, for ill-conditioned formulas (nullptr: not reported).
  double (*condition)(const float* in, const float* params) = nullptr;
  FastForm fast;
  std::vector<InputSet> sets;
};

// Formulas the fast path has no hook for, and why (the report says so).
struct NoHook {
  std::string formula, reason;
};

const std::vector<FormulaDef>& catalogue();
const std::vector<NoHook>& no_hook_reasons();

}  // namespace shadeproof::formulas_report::detail
