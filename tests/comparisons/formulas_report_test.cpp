// `shadeproof formulas` on a reduced sample: the report's structure, and facts that must hold
// whatever the fast path's kernels do (naive float32 at high shininess, the reference's own
// convergence, NaN inputs reported).
#include "shadeproof/formulas_report/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace shadeproof::formulas_report {
namespace {

// One run shared by the tests: 48 points per set, no timing (deterministic).
const Report& reduced() {
  static const Report report = [] {
    Options o;
    o.samples = 48;
    o.seed = 7;
    o.timing = false;
    return run(o);
  }();
  return report;
}

const Measurement* row(const std::string& formula, const std::string& set,
                       const std::string& variant) {
  for (const Measurement& m : reduced().rows)
    if (m.formula == formula && m.input_set == set && m.variant == variant) return &m;
  return nullptr;
}

TEST(FormulasReport, UlpDistanceCountsFloatsBetween) {
  EXPECT_EQ(ulp_distance(1.0f, 1.0f), 0u);
  EXPECT_EQ(ulp_distance(0.0f, -0.0f), 0u);
  EXPECT_EQ(ulp_distance(1.0f, std::nextafter(1.0f, 2.0f)), 1u);
  // Across zero: the smallest subnormals on each side are 2 apart.
  const float tiny = std::numeric_limits<float>::denorm_min();
  EXPECT_EQ(ulp_distance(-tiny, tiny), 2u);
  EXPECT_EQ(ulp_distance(std::numeric_limits<float>::max(),
                         std::numeric_limits<float>::infinity()), 1u);
}

TEST(FormulasReport, EveryFormulaHasEverySetForNaiveAndDouble) {
  const Report& r = reduced();
  ASSERT_EQ(r.formulas.size(), formula_names().size());
  const std::set<std::string> required = {"face_normal", "normalize", "reflect", "refract_cos_t",
                                          "refract_T", "lambert", "phong_specular",
                                          "blinn_halfway", "blinn_specular",
                                          "attenuation_inverse_square",
                                          "attenuation_polynomial", "attenuation_clamped",
                                          "beckmann_D", "ggx_D", "cook_torrance_G",
                                          "fresnel_schlick", "perspective_weights",
                                          "vertex_normal_average", "vertex_normal_area",
                                          "vertex_normal_angle", "sphere_normal",
                                          "multi_light_sum", "direct_illumination_1_light",
                                          "direct_illumination_3_lights", "cook_torrance",
                                          "gouraud_scanline", "barycentric_interpolation",
                                          "phong_normal_interpolation"};
  std::set<std::string> present;
  for (const FormulaInfo& f : r.formulas) {
    present.insert(f.name);
    EXPECT_FALSE(f.sets.empty()) << f.name;
    for (const std::string& s : f.sets)
      for (const char* v : {"naive_f32", "double"}) {
        const Measurement* m = row(f.name, s, v);
        ASSERT_NE(m, nullptr) << f.name << " / " << s << " / " << v;
        EXPECT_EQ(m->points, 48u);
        EXPECT_EQ(m->compared + m->special_mismatch + m->excluded, m->points);
        EXPECT_LE(m->mean_ulp, m->max_ulp);
        EXPECT_DOUBLE_EQ(m->max_bits, std::log2(1 + m->max_ulp));
        EXPECT_LT(m->ns_per_eval, 0) << "timing was off";
      }
  }
  for (const std::string& name : required) EXPECT_TRUE(present.count(name)) << name;
}

TEST(FormulasReport, DoubleBeatsNaiveFloatOnPhongAtShininess1e4) {
  const Measurement* naive = row("phong_specular", "near 1 n=10000", "naive_f32");
  const Measurement* dbl = row("phong_specular", "near 1 n=10000", "double");
  ASSERT_NE(naive, nullptr);
  ASSERT_NE(dbl, nullptr);
  // A 1-ulp error of R·V ≈ 1 (2⁻²⁴) becomes ≈ n·2⁻²⁴ relative in (R·V)ⁿ: hundreds of ulp.
  EXPECT_GT(naive->max_ulp, 100);
  // double keeps R·V to 2⁻⁵³: after one rounding to float, at most one ulp off.
  EXPECT_LE(dbl->max_ulp, 1);
}

TEST(FormulasReport, ReferenceAt256AgreesWith512To240Bits) {
  ASSERT_FALSE(reduced().reference.empty());
  for (const ReferenceCheck& c : reduced().reference) {
    // Refraction near TIR, the exact Fresnel at η → 1, cancelling vertex normals and the
    // whole Cook–Torrance at its peak and at grazing lose log2 κ bits in any precision:
    // measured against κ (each formula's condition function states it). Values beyond float range are not compared (see measure.cpp).
    EXPECT_GE(c.min_conditioned_bits, 240) << c.formula << " / " << c.input_set;
    const bool conditioned = std::any_of(reduced().rows.begin(), reduced().rows.end(),
                                         [&](const Measurement& m) {
                                           return m.formula == c.formula && m.conditioned;
                                         });
    if (!conditioned) {
      EXPECT_GE(c.min_agreeing_bits, 240) << c.formula << " / " << c.input_set;
    }
  }
}

TEST(FormulasReport, NaNInputsAreReportedNotCrashing) {
  const Measurement* m = row("normalize", "nan_inf_inputs", "naive_f32");
  ASSERT_NE(m, nullptr);
  // Every point has a NaN or ±inf component: the naive v/|v| gives NaN in at least one output.
  EXPECT_EQ(m->nan_produced, m->points);
  const Measurement* lambert = row("lambert", "nan_inf_inputs", "double");
  ASSERT_NE(lambert, nullptr);
  EXPECT_GT(lambert->nan_produced, 0u);
}

TEST(FormulasReport, FastPathVariantsAppearWhereTheHookHasTheFormula) {
  const Report& r = reduced();
  const bool has_fast = std::any_of(r.variants.begin(), r.variants.end(), [](const auto& v) {
    return v.rfind("fast_", 0) == 0;
  });
  if (!has_fast) GTEST_SKIP() << "no fast path in this build";
  for (const std::string& v : r.variants) {
    if (v.rfind("fast_", 0) != 0) continue;
    EXPECT_NE(row("phong_specular", "random n=1000", v), nullptr) << v;
    EXPECT_NE(row("face_normal", "random", v), nullptr) << v;
    EXPECT_NE(row("perspective_weights", "random w in [1, 100]", v), nullptr) << v;
    EXPECT_EQ(row("gouraud_scanline", "random", v), nullptr) << v;
  }
  // At TIR the fast path returns R_v, the lecture's T is 0: those points are excluded.
  const Measurement* tir = row("refract_T", "near TIR eta=1/1.5", "fast_accurate_scalar");
  if (tir != nullptr) {
    EXPECT_GT(tir->excluded, 0u);
  }
}

TEST(FormulasReport, SameSeedSameReport) {
  Options o;
  o.samples = 16;
  o.seed = 3;
  o.timing = false;
  o.only = {"blinn_specular", "refract_T"};
  EXPECT_EQ(to_json(run(o)).dump(), to_json(run(o)).dump());
  o.seed = 4;
  Options p = o;
  p.seed = 3;
  EXPECT_NE(to_json(run(o)).dump(), to_json(run(p)).dump());
}

}  // namespace
}  // namespace shadeproof::formulas_report
