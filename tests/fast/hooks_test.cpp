// The formula hook: each formula with an input-independent contract, on every target and in
// both modes, against a double-precision evaluation at seeded random inputs in its domain.
#include "test_scenes.hpp"

#include "shadeproof/fast/test_hooks.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <random>

namespace shadeproof::fast::testing {
namespace {

using hooks::Formula;

double ulps(float got, double want) {  // in units of the float spacing at want
  const float w = static_cast<float>(want);
  const double spacing = std::nextafter(std::abs(w), INFINITY) - std::abs(w);
  return std::abs(static_cast<double>(got) - want) / spacing;
}

struct Case {
  Formula formula;
  std::function<double(const double*)> exact;  // output 0 from the inputs
  double lo, hi;                               // every input uniform in [lo, hi]
};

class HooksTest : public TargetTest {};

TEST_P(HooksTest, FixedBoundsHold) {
  const Case cases[] = {
      {Formula::reciprocal_sqrt, [](const double* x) { return 1 / std::sqrt(x[0]); }, 1e-3, 1e3},
      {Formula::reciprocal, [](const double* x) { return 1 / x[0]; }, 1e-3, 1e3},
      {Formula::difference_of_products,
       [](const double* x) { return x[0] * x[1] - x[2] * x[3]; }, -2, 2},
      {Formula::fresnel_schlick,
       [](const double* x) { return 0.04 + 0.96 * std::pow(1 - x[0], 5); }, 0.5, 1},
  };
  std::mt19937 rng(12345);
  const std::size_t n = 20000;
  for (const Case& c : cases) {
    const auto& info = hooks::formulas().at(static_cast<std::size_t>(c.formula));
    std::uniform_real_distribution<double> u(c.lo, c.hi);
    std::vector<std::vector<float>> in(static_cast<std::size_t>(info.inputs), std::vector<float>(n));
    for (auto& v : in)
      for (float& x : v) x = static_cast<float>(u(rng));
    std::vector<float> out(n);
    std::vector<const float*> ip;
    for (auto& v : in) ip.push_back(v.data());
    float* op[1] = {out.data()};
    const float params[4] = {0.04f, 0, 0, 0};
    for (Mode mode : {Mode::accurate, Mode::fast}) {
      hooks::evaluate(c.formula, GetParam(), mode, n, ip.data(), op, params);
      double worst = 0;
      for (std::size_t i = 0; i < n; ++i) {
        double x[4];
        for (int k = 0; k < info.inputs; ++k) x[k] = in[static_cast<std::size_t>(k)][i];
        const double want = c.exact(x);
        if (c.formula == Formula::difference_of_products && std::abs(want) < 1e-3) continue;
        worst = std::max(worst, ulps(out[i], want));
      }
      const double bound = mode == Mode::accurate ? info.max_ulp_accurate : info.max_ulp_fast;
      EXPECT_LE(worst, bound + 0.5) << info.name << " mode " << int(mode);  // + output rounding
    }
  }
}

SHADEPROOF_INSTANTIATE_FOR_TARGETS(HooksTest);

}  // namespace
}  // namespace shadeproof::fast::testing
