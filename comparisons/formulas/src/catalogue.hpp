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
struct FastForm {
  int hook = -1;  // hooks::Formula, -1: the hook has no such formula
  int hook_inputs = 0, hook_outputs = 0;
  // The hook's inputs and parameters from a point's inputs and the set's parameters.
  std::function<void(const float* in, const float* params, float* hook_in, float* hook_params)>
      adapt;
  // Points where the hook follows another convention (e.g. R_v at TIR): not compared.
  std::function<bool(const float* in, const float* params)> excluded;
};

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

const std::vector<FormulaDef>& catalogue();

}  // namespace shadeproof::formulas_report::detail
