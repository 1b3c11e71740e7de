// shadeproof/testing.hpp: EXPECT_FORMULA_ULP passes an implementation within its ULPs and fails
// one beyond them with the inputs, both values, the distance and the bits of error; the stiff
// cases are those of `shadeproof formulas`; a wrong arity or an unknown formula is a failure
// that says so.
#if __has_include("shadeproof/testing.hpp") && defined(SHADEPROOF_HAVE_TESTING_HELPER)
#include "shadeproof/testing.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace {

using V3 = std::array<float, 3>;

// Blinn in double, rounded once: within an ulp or so of the truth everywhere.
float careful_blinn(const V3& N, const V3& H, float n) {
  const double d = double(N[0]) * double(H[0]) + double(N[1]) * double(H[1]) +
                   double(N[2]) * double(H[2]);
  return n == 0 ? 1.0f : static_cast<float>(std::pow(std::max(d, 0.0), double(n)));
}
// As one might write it in float: the dot product's rounding is raised to the power n.
float naive_blinn(const V3& N, const V3& H, float n) {
  return std::pow(std::max(N[0] * H[0] + N[1] * H[1] + N[2] * H[2], 0.0f), n);
}
// The C ABI of `formulas --variant`.
void abi_blinn(const float* in, const float* params, float* out) {
  out[0] = careful_blinn({in[0], in[1], in[2]}, {in[3], in[4], in[5]}, params[0]);
}
float five_floats(float, float, float, float, float) { return 0; }

const V3 kN = {0.6f, 0.0f, 0.8f};
const V3 kH = {0.6f, 0.0141f, 0.7999f};

TEST(TestingHelper, PassesWithinItsUlpsAndThroughTheAbi) {
  EXPECT_FORMULA_ULP(blinn_specular, careful_blinn, {kN, kH, 10000.0f}, 1);
  EXPECT_FORMULA_ULP(blinn_specular, abi_blinn, {kN, kH, 10000.0f}, 1);
  // A lambda (named first: a macro argument cannot hold its commas), a 3-vector result.
  const auto careful_reflect = [](const V3& L, const V3& N) {
    double d = 0;
    for (int k = 0; k < 3; ++k) d += double(N[k]) * double(L[k]);
    V3 r{};
    for (int k = 0; k < 3; ++k) r[k] = float(2 * d * double(N[k]) - double(L[k]));
    return r;
  };
  const V3 L = {0.0f, 0.6f, 0.8f}, N = {0.0f, 0.0f, 1.0f};
  EXPECT_FORMULA_ULP(reflect, careful_reflect, {L, N}, 1);
}

TEST(TestingHelper, FailsBeyondItsUlpsSayingWhereAndHowFar) {
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter capture(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    EXPECT_FORMULA_ULP(blinn_specular, naive_blinn, {kN, kH, 10000.0f}, 4);
  }
  ASSERT_EQ(failures.size(), 1);
  EXPECT_TRUE(failures.GetTestPartResult(0).nonfatally_failed());
  const std::string message = failures.GetTestPartResult(0).message();
  // 0.449362069 and 0.449469209 are 3595 floats apart (spacing 2^-25 on [0.25, 0.5)).
  for (const char* part :
       {"blinn_specular: naive_blinn is 3595 ulp from the truth (at most 4 allowed)",
        "inputs N, H; n: (0.600000024, 0, 0.800000012, 0.600000024, 0.0141000003, 0.799899995); (10000)",
        "naive_blinn: (0.449362069)", "truth: (0.449469209)", "3595 ulp apart, 11.8122 bits of error"})
    EXPECT_NE(message.find(part), std::string::npos) << part << "\n" << message;
}

TEST(TestingHelper, WrongArityAndUnknownFormulasFailSayingSo) {
  EXPECT_NONFATAL_FAILURE(EXPECT_FORMULA_ULP(blinn_specular, careful_blinn, {kN, kH}, 1),
                          "blinn_specular takes 7 floats");
  EXPECT_NONFATAL_FAILURE(EXPECT_FORMULA_ULP(blinn_specular, five_floats, {kN, kH, 1.0f}, 1),
                          "the function takes 5 floats, the point has 7");
  EXPECT_NONFATAL_FAILURE(EXPECT_FORMULA_ULP(blinn_speculer, careful_blinn, {kN, kH, 1.0f}, 1),
                          "no formula 'blinn_speculer'");
  EXPECT_NONFATAL_FAILURE(EXPECT_FORMULA_ULP(blinn_speculer, abi_blinn, {kN, kH, 1.0f}, 1),
                          "no formula 'blinn_speculer'");
}

TEST(TestingHelper, StiffInputsAreTheReportsNamedCases) {
  const auto points = shadeproof::testing::stiff_inputs("blinn_specular", 5);
  std::set<std::string> sets;
  for (const auto& p : points) {
    sets.insert(p.set);
    EXPECT_EQ(p.floats.size(), 7u);
    EXPECT_NE(p.set.rfind("random", 0), 0u) << p.set;
  }
  EXPECT_TRUE(sets.count("near 1 n=10000")) << "the n = 10⁴ case";
  EXPECT_TRUE(sets.count("nan_inf_inputs"));
  EXPECT_EQ(points.size(), 5 * sets.size());
  // The careful form holds over all of them; the naive one fails, naming its worst sets.
  EXPECT_FORMULA_ULP_STIFF(blinn_specular, careful_blinn, 2);
  EXPECT_NONFATAL_FAILURE(EXPECT_FORMULA_ULP_STIFF(blinn_specular, naive_blinn, 4),
                          "set \"near 1 n=10000\": ");
}

}  // namespace
#endif
