// The fast path's contracts: every formula of the hook with a stated contract (its comment in
// fast/src/kernels-inl.h and hooks::FormulaInfo), in both modes, on every target this CPU
// runs, over the whole catalogue (the named stiff cases and the seeded random sets) against
// the 256-bit reference. Where the comment makes the bound a multiple of a condition number
// κ (refraction near TIR, the exact Fresnel at η → 1, a power of nearly-unit vectors), the
// check is error ≤ bound(κ) at each point.
#include "shadeproof/formulas_report/report.hpp"

#include <gtest/gtest.h>

#include <set>

namespace shadeproof::formulas_report {
namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class FormulaContracts : public ::testing::TestWithParam<std::string> {};

TEST_P(FormulaContracts, HoldOverTheCatalogue) {
  if (GetParam() == "none") GTEST_SKIP() << "no fast path in this build";
  Options o;
  o.samples = 160;
  o.seed = 11;
  o.timing = false;
  const std::vector<ContractCheck> checks = check_contracts(o, GetParam());
  std::set<std::string> formulas;
  std::size_t checked = 0;
  for (const ContractCheck& c : checks) {
    formulas.insert(c.formula);
    checked += c.checked;
    EXPECT_EQ(c.checked + c.outside, c.points);
    EXPECT_LE(c.max_ratio, 1.0) << c.formula << " / " << c.input_set << " / " << c.mode << " on "
                                << c.target << ": " << c.error_at_worst << " ulp"
                                << (c.absolute ? " of 1" : "") << " against a bound of "
                                << c.bound_at_worst << " at (" << joined(c.worst_input) << ")"
                                << (c.kappa.empty() ? "" : "; " + c.kappa);
  }
  // Every formula with a stated contract is checked, at many points.
  for (const char* name : {"normalize", "reflect", "refract_T", "phong_specular", "blinn_specular",
                           "attenuation_inverse_square", "attenuation_polynomial",
                           "attenuation_clamped", "beckmann_D", "ggx_D", "cook_torrance_G",
                           "fresnel_schlick", "fresnel_exact", "face_normal",
                           "barycentric_interpolation", "perspective_weights",
                           "phong_normal_interpolation"})
    EXPECT_TRUE(formulas.count(name)) << name;
  EXPECT_GT(checked, 5000u);
}

std::vector<std::string> targets() {
  std::vector<std::string> t = fast_targets();
  if (t.empty()) t.push_back("none");
  return t;
}

std::string target_param_name(const ::testing::TestParamInfo<std::string>& param) {
  return param.param;
}

INSTANTIATE_TEST_SUITE_P(Targets, FormulaContracts, ::testing::ValuesIn(targets()),
                         target_param_name);

}  // namespace
}  // namespace shadeproof::formulas_report
