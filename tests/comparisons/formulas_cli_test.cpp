// `shadeproof formulas` as CI runs it, on a reduced sample: the JSON names every formula of
// the specification and every named stiff case, and --out writes the report and its plots.
#include "cli_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace shadeproof {
namespace {

namespace fs = std::filesystem;

// The output folder of this process (ctest may run the tests of this file in parallel).
fs::path out_dir() {
  return fs::temp_directory_path() / ("shadeproof_formulas_cli_test_" + std::to_string(::getpid()));
}

const nlohmann::json& reduced_run() {
  static const nlohmann::json j = [] {
    const fs::path dir = out_dir();
    fs::remove_all(dir);
    // --json into the --out directory, which does not exist yet: --out is created first.
    const test::CliRun run = test::run_shadeproof(
        "formulas", "--samples 12 --seed 5 --out '" + dir.string() + "' --json '" +
                        (dir / "copy.json").string() + "'");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    std::ifstream copy(dir / "copy.json");
    EXPECT_TRUE(copy.good()) << "no --json file";
    std::ifstream f(dir / "formulas.json");
    return f ? nlohmann::json::parse(f) : nlohmann::json();
  }();
  return j;
}

// formula → its input set names.
std::map<std::string, std::set<std::string>> sets_of(const nlohmann::json& j) {
  std::map<std::string, std::set<std::string>> out;
  for (const auto& f : j.at("formulas"))
    for (const auto& s : f.at("input_sets")) out[f.at("name")].insert(s.get<std::string>());
  return out;
}

bool has_set(const std::set<std::string>& sets, const std::string& part) {
  for (const std::string& s : sets)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

void every_formula_of_the_specification() {
  const auto sets = sets_of(reduced_run());
  for (const char* name :
       {"face_normal", "vertex_normal_average", "vertex_normal_area", "vertex_normal_angle",
        "sphere_normal", "normalize", "reflect", "refract_cos_t", "refract_T", "ambient",
        "lambert", "phong_specular", "blinn_halfway", "blinn_specular",
        "attenuation_inverse_square", "attenuation_polynomial", "attenuation_clamped",
        "multi_light_sum", "direct_illumination_1_light", "direct_illumination_3_lights",
        "beckmann_D", "ggx_D", "cook_torrance_G", "fresnel_schlick", "fresnel_exact",
        "cook_torrance", "gouraud_scanline", "barycentric_interpolation", "perspective_weights",
        "phong_normal_interpolation"}) {
    ASSERT_TRUE(sets.count(name)) << name;
    EXPECT_TRUE(sets.at(name).count("nan_inf_inputs")) << name << " has no NaN/Inf set";
  }
}

void every_named_stiff_case() {
  const auto sets = sets_of(reduced_run());
  const std::pair<const char*, const char*> cases[] = {
      {"lambert", "grazing N·L -> 0+"}, {"lambert", "N·L exactly 0"},
      {"lambert", "slightly negative N·L"}, {"lambert", "back-facing light"},
      {"direct_illumination_1_light", "grazing N·L -> 0+"},
      {"direct_illumination_1_light", "N·L exactly 0"},
      {"direct_illumination_1_light", "slightly negative N·L"},
      {"direct_illumination_3_lights", "back-facing light"},
      {"multi_light_sum", "back-facing light"},
      {"phong_specular", "near 1 n=1"}, {"phong_specular", "near 1 n=1000"},
      {"phong_specular", "near 1 n=10000"}, {"phong_specular", "near 1 n=100000"},
      {"blinn_specular", "near 1 n=100000"}, {"direct_illumination_1_light", "n=100000, N·H -> 1"},
      {"refract_T", "near TIR eta=1/1.5"}, {"refract_T", "at TIR (critical angle) eta=1/1.5"},
      {"refract_cos_t", "near TIR eta=1/1.5"}, {"refract_cos_t", "grazing c->0 eta=1.5"},
      {"refract_cos_t", "grazing c->0 eta=2.42"}, {"refract_cos_t", "grazing c->0 eta=1+2^-20"},
      {"attenuation_polynomial", "d -> 0"}, {"attenuation_polynomial", "d = 1e10"},
      {"attenuation_polynomial", "k0 = 0"}, {"direct_illumination_1_light", "d -> 0"},
      {"ambient", "denormal"}, {"ambient", "near overflow"},
      {"direct_illumination_3_lights", "denormal colours"},
      {"direct_illumination_3_lights", "near-overflow colours"},
      {"vertex_normal_average", "nearly cancelling normals"},
      {"phong_normal_interpolation", "nearly cancelling normals"},
      {"face_normal", "sliver"}, {"face_normal", "needle"},
      {"vertex_normal_area", "sliver faces"}, {"vertex_normal_angle", "needle faces"},
      {"face_normal", "offset 4 decades"}, {"face_normal", "offset 7 decades"},
      {"direct_illumination_1_light", "offset 7 decades"}, {"sphere_normal", "offset 7 decades"},
      {"normalize", "tiny"}, {"normalize", "huge"},
      {"gouraud_scanline", "y1 = y2"}, {"gouraud_scanline", "y1 ≈ y2"},
      {"perspective_weights", "w -> 0+"},
      {"cook_torrance", "roughness -> 0"}, {"cook_torrance", "roughness = 1"},
      {"cook_torrance", "Fresnel at grazing"}, {"fresnel_exact", "grazing c"},
      {"fresnel_schlick", "grazing c"}};
  for (const auto& [formula, part] : cases) {
    ASSERT_TRUE(sets.count(formula)) << formula;
    EXPECT_TRUE(has_set(sets.at(formula), part)) << formula << ": no set named like '" << part << "'";
  }
}

void report_convergence_and_plots_written() {
  const nlohmann::json& j = reduced_run();
  ASSERT_TRUE(j.contains("reference_check"));
  for (const auto& c : j.at("reference_check")) {
    ASSERT_EQ(c.at("convergence").size(), 3u);
    EXPECT_EQ(c.at("convergence")[0].at("bits"), 64);
    EXPECT_EQ(c.at("convergence")[1].at("bits"), 113);
    EXPECT_EQ(c.at("convergence")[2].at("bits"), 256);
  }
  const fs::path dir = out_dir();
  EXPECT_TRUE(fs::exists(dir / "formulas.md"));
  // The plots need matplotlib (Debian's python3-matplotlib in CI).
  EXPECT_TRUE(fs::exists(dir / "formulas_bits.png"));
  EXPECT_TRUE(fs::exists(dir / "formulas_error_time.png"));
}

// One reduced run (seconds), three checks.
TEST(FormulasCli, ReducedRunCoversTheSpecification) {
  every_formula_of_the_specification();
  every_named_stiff_case();
  report_convergence_and_plots_written();
  std::error_code ec;
  fs::remove_all(out_dir(), ec);
}

// Refusals before any measurement: an unknown formula is named with the known ones; a --json
// file in a missing directory and a negative seed are refused.
TEST(FormulasCli, BadOptionsAreRefusedBeforeMeasuring) {
  const test::CliRun unknown = test::run_shadeproof("formulas", "--only reflect_view");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--only: reflect_view: no such formula"), std::string::npos)
      << unknown.output;
  EXPECT_NE(unknown.output.find("reflect, refract_cos_t"), std::string::npos) << unknown.output;
  const fs::path missing = out_dir() / "none" / "x.json";
  const test::CliRun json = test::run_shadeproof("formulas", "--samples 2 --json '" + missing.string() + "'");
  EXPECT_EQ(json.exit_code, 2) << json.output;
  EXPECT_NE(json.output.find("--json: " + missing.string()), std::string::npos) << json.output;
  EXPECT_NE(json.output.find("does not exist"), std::string::npos) << json.output;
  EXPECT_FALSE(fs::exists(missing.parent_path()));
  const test::CliRun seed = test::run_shadeproof("formulas", "--seed -5");
  EXPECT_EQ(seed.exit_code, 2) << seed.output;
  EXPECT_NE(seed.output.find("--seed: must be a whole number"), std::string::npos) << seed.output;
}

}  // namespace
}  // namespace shadeproof
