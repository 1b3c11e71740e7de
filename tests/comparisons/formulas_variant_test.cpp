// `shadeproof formulas --variant NAME=LIB.so`: a user's library measured exactly like our own
// variants; formulas without a function skipped and said so; a crash, a hang or NaN in the
// user's function a row of the report, never its end; bad libraries refused naming the file.
#if __has_include("shadeproof/formulas_report/report.hpp") && defined(SHADEPROOF_TEST_VARIANT_good)
#include "shadeproof/formulas_report/report.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace shadeproof::formulas_report {
namespace {

namespace fs = std::filesystem;

Options options_with(const std::string& path, std::vector<std::string> only) {
  Options o;
  o.samples = 40;
  o.timing = false;
  o.only = std::move(only);
  o.user_variants = {{"mine", path}};
  o.user_time_limit = 2;
  return o;
}

const Measurement* row(const Report& r, const std::string& formula, const std::string& set,
                       const std::string& variant) {
  for (const Measurement& m : r.rows)
    if (m.formula == formula && m.input_set == set && m.variant == variant) return &m;
  return nullptr;
}

// The formula's first input set (a random one: "random n=1", "random d in [0.1, 100]", …).
std::string first_set(const Report& r, const std::string& formula) {
  for (const FormulaInfo& f : r.formulas)
    if (f.name == formula && !f.sets.empty()) return f.sets.front();
  return "?";
}

TEST(FormulasVariant, MeasuredLikeOursWithFailuresAsRows) {
  const Report r = run(options_with(SHADEPROOF_TEST_VARIANT_good,
                                    {"blinn_specular", "phong_specular", "attenuation_inverse_square",
                                     "attenuation_polynomial", "attenuation_clamped"}));
  ASSERT_NE(std::find(r.variants.begin(), r.variants.end(), "mine"), r.variants.end());
  ASSERT_EQ(r.user_variants.size(), 1u);
  const UserVariantInfo& info = r.user_variants[0];
  for (const char* f : {"blinn_specular", "attenuation_inverse_square", "attenuation_polynomial",
                        "attenuation_clamped"}) {
    EXPECT_NE(std::find(info.implemented.begin(), info.implemented.end(), f), info.implemented.end()) << f;
  }
  EXPECT_NE(std::find(info.missing.begin(), info.missing.end(), "phong_specular"), info.missing.end());

  const FormulaInfo* blinn = nullptr;
  for (const FormulaInfo& f : r.formulas)
    if (f.name == "blinn_specular") blinn = &f;
  ASSERT_NE(blinn, nullptr);
  for (const std::string& set : blinn->sets) {
    // The same operations as our `double` variant: the same figures, point for point.
    const Measurement* mine = row(r, "blinn_specular", set, "mine");
    const Measurement* ours = row(r, "blinn_specular", set, "double");
    ASSERT_NE(mine, nullptr) << set;
    ASSERT_NE(ours, nullptr) << set;
    EXPECT_TRUE(mine->failure.empty()) << set << ": " << mine->failure;
    EXPECT_EQ(mine->compared, ours->compared) << set;
    EXPECT_EQ(mine->max_ulp, ours->max_ulp) << set;
    EXPECT_EQ(mine->mean_ulp, ours->mean_ulp) << set;
    EXPECT_EQ(mine->nan_produced, ours->nan_produced) << set;
    EXPECT_EQ(mine->special_mismatch, ours->special_mismatch) << set;
  }
  const std::string phong = first_set(r, "phong_specular");
  EXPECT_EQ(row(r, "phong_specular", phong, "mine"), nullptr);  // no function: no row
  EXPECT_NE(row(r, "phong_specular", phong, "double"), nullptr);

  // The crash and the hang: rows that say so, and every later row still measured.
  const Measurement* crash = row(r, "attenuation_inverse_square", first_set(r, "attenuation_inverse_square"), "mine");
  ASSERT_NE(crash, nullptr);
  EXPECT_NE(crash->failure.find("crashed: signal 11"), std::string::npos) << crash->failure;
  EXPECT_EQ(crash->compared, 0u);
  const Measurement* hang = row(r, "attenuation_clamped", first_set(r, "attenuation_clamped"), "mine");
  ASSERT_NE(hang, nullptr);
  EXPECT_NE(hang->failure.find("did not finish within 2 s"), std::string::npos) << hang->failure;
  // NaN on every point: counted, and where the reference is a number, a mismatch.
  const Measurement* nan = row(r, "attenuation_polynomial", first_set(r, "attenuation_polynomial"), "mine");
  ASSERT_NE(nan, nullptr);
  EXPECT_TRUE(nan->failure.empty());
  EXPECT_EQ(nan->nan_produced, nan->points);
  EXPECT_EQ(nan->special_mismatch, nan->points);

  const std::string md = to_markdown(r);
  EXPECT_NE(md.find("Your variant `mine`"), std::string::npos);
  EXPECT_NE(md.find("skipped, no function: phong_specular"), std::string::npos) << md.substr(0, 3000);
  EXPECT_NE(md.find("| mine | failed: crashed: signal 11"), std::string::npos);
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["user_variants"][0]["name"], "mine");
  bool failure_in_json = false;
  for (const auto& m : j["measurements"])
    failure_in_json |= m.contains("failure") && m["variant"] == "mine";
  EXPECT_TRUE(failure_in_json);
}

void expect_refused(const Options& options, const std::string& file, const std::string& problem) {
  try {
    run(options);
    ADD_FAILURE() << "accepted " << file;
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(FormulasVariant, BadLibrariesAreRefusedNamingTheFile) {
  const std::vector<std::string> one = {"blinn_specular"};
  const fs::path dir = fs::path(::testing::TempDir()) / "shadeproof_variant_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  expect_refused(options_with((dir / "missing.so").string(), one), (dir / "missing.so").string(),
                 "");
  const std::string text = (dir / "text.so").string();
  std::ofstream(text) << "not a library\n";
  expect_refused(options_with(text, one), text, "cannot be loaded as a shared library");
  // Another architecture: our own library with its ELF machine field set to AArch64 (183).
  const std::string arm = (dir / "aarch64.so").string();
  {
    std::ifstream in(SHADEPROOF_TEST_VARIANT_good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 20u);
    bytes[18] = static_cast<char>(183);
    bytes[19] = 0;
    std::ofstream(arm, std::ios::binary) << bytes;
  }
  expect_refused(options_with(arm, one), arm, "cannot be loaded as a shared library");
  expect_refused(options_with(SHADEPROOF_TEST_VARIANT_abi2, one), SHADEPROOF_TEST_VARIANT_abi2,
                 "shadeproof_variant_abi() is 2");
  expect_refused(options_with(SHADEPROOF_TEST_VARIANT_no_abi, one), SHADEPROOF_TEST_VARIANT_no_abi,
                 "exports no shadeproof_variant_abi");
  // Names: one of ours, or not a name.
  Options taken = options_with(SHADEPROOF_TEST_VARIANT_good, one);
  taken.user_variants[0].name = "double";
  expect_refused(taken, "--variant", "taken");
  Options odd = options_with(SHADEPROOF_TEST_VARIANT_good, one);
  odd.user_variants[0].name = "my variant";
  expect_refused(odd, "--variant", "1 to 64");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shadeproof::formulas_report
#endif
