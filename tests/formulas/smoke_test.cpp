// Every header compiles and links at every scalar type (one call of the top-level formula).
#include "shadeproof/formulas/formulas.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace shadeproof::formulas {
namespace {

TEST(FormulasSmoke, DirectIlluminationOfOneLambertLightAtEveryPrecision) {
  // Kd = 0.5, Id = 1, N·L = 1: I = 0.5 in every channel, exactly, at every precision.
  const auto check = []<class S>() {
    const Vec3<S> N(S(0), S(0), S(1));
    MaterialTerms<S> m{Vec3<S>::Zero(), Vec3<S>::Constant(S(0.5)), Vec3<S>::Zero(),
                       Vec3<S>::Zero(), S(1), model::SpecularModel::none,
                       CookTorranceParams<S>{S(0.3), model::Distribution::beckmann,
                                             model::FresnelForm::schlick, Vec3<S>::Zero()}};
    const std::vector<LightAtPoint<S>> lights{
        {N, S(1), Vec3<S>::Zero(), Vec3<S>::Ones(), Vec3<S>::Ones()}};
    return to_float(direct_illumination(m, Vec3<S>(Vec3<S>::Zero()), N, N, lights).x());
  };
  for (const int bits : {24, 53, 64, 113, 200}) {
    EXPECT_EQ(with_precision(bits, check), 0.5f) << bits << " bits";
  }
}

}  // namespace
}  // namespace shadeproof::formulas
