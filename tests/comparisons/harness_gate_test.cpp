// Gate files: what is accepted, and that every refusal names the file, field and problem.
#if __has_include("shadeproof/harness/gate.hpp")
#include "shadeproof/harness/gate.hpp"

#include "harness/harness_test_util.hpp"
#include "shadeproof/harness/suite.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

namespace shadeproof::harness {
namespace {

const std::vector<std::string> kScenes = {"cube", "sphere"};

const char* kValid = R"({
  "version": 1, "why": "test gate",
  "default": {"why": "defaults", "pairs": [
    {"a": "fast-accurate", "fail": 1e-5, "fail-ulp": 64, "why": "float32 arithmetic"},
    {"a": "fast-fast", "b": "reference-f32in", "failpercent": 0.5, "hardfail": 0.1,
     "allow-coverage": 3, "why": "approximations"}]},
  "scenes": {"sphere": {"why": "override", "pairs": [
    {"a": "reference-53", "fail": 0, "fail-ulp": 1, "why": "one rounding"}]}}
})";

TEST(HarnessGate, ParsesPairsThresholdsAndOverrides) {
  const Gate gate = parse_gate(kValid, "gate.json", kScenes);
  const auto& cube = gate.pairs_for("cube");
  ASSERT_EQ(cube.size(), 2u);
  EXPECT_EQ(cube[0].a, "fast-accurate");
  EXPECT_EQ(cube[0].b, "truth");  // the default partner
  EXPECT_EQ(cube[0].thresholds.fail, 1e-5);
  ASSERT_TRUE(cube[0].thresholds.fail_ulp.has_value());
  EXPECT_EQ(*cube[0].thresholds.fail_ulp, 64u);
  EXPECT_EQ(cube[0].pointer, "/default/pairs/0");
  EXPECT_EQ(cube[1].b, "reference-f32in");
  EXPECT_EQ(cube[1].thresholds.failpercent, 0.5);
  EXPECT_EQ(cube[1].thresholds.hardfail.value_or(-1), 0.1);
  EXPECT_EQ(cube[1].thresholds.allow_coverage, 3u);
  EXPECT_EQ(cube[1].thresholds.fail, 1e-6);  // idiff's default
  const auto& sphere = gate.pairs_for("sphere");
  ASSERT_EQ(sphere.size(), 1u);
  EXPECT_EQ(sphere[0].a, "reference-53");
  EXPECT_EQ(sphere[0].why, "one rounding");
}

struct BadGate {
  const char* name;
  std::string text;
  std::string pointer;
  std::string problem;  // a part of the message
};

std::string with_pair(const std::string& pair) {
  return R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": [)" + pair + "]}}";
}

class HarnessGateRefuses : public ::testing::TestWithParam<BadGate> {};

TEST_P(HarnessGateRefuses, NamingFileFieldAndProblem) {
  const BadGate& bad = GetParam();
  try {
    parse_gate(bad.text, "suite/gate.json", kScenes);
    FAIL() << "accepted: " << bad.text;
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "suite/gate.json");
    EXPECT_EQ(e.where(), bad.pointer);
    EXPECT_NE(e.problem().find(bad.problem), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HarnessGateRefuses,
    ::testing::Values(
        BadGate{"not_json", "{", "line 1, column 2", "syntax error"},
        BadGate{"version", R"({"version": 2, "why": "w", "default": {"why": "d", "pairs": []}})",
                "/version", "version"},
        BadGate{"unknown_top_key",
                R"({"version": 1, "why": "w", "defaults": {}, "default": {"why": "d", "pairs": []}})",
                "/defaults", "unknown key 'defaults'"},
        BadGate{"no_default", R"({"version": 1, "why": "w"})", "/", "'default'"},
        BadGate{"unknown_pair_key", with_pair(R"({"a": "fast-fast", "fial": 1, "why": "x"})"),
                "/default/pairs/0/fial", "unknown key 'fial'"},
        BadGate{"unknown_configuration", with_pair(R"({"a": "fast-acurate", "why": "x"})"),
                "/default/pairs/0/a", "unknown configuration 'fast-acurate'"},
        BadGate{"unknown_b", with_pair(R"({"a": "fast-fast", "b": "mesa", "why": "x"})"),
                "/default/pairs/0/b", "unknown configuration 'mesa'"},
        BadGate{"missing_a", with_pair(R"({"b": "fast-fast", "why": "x"})"), "/default/pairs/0",
                "'a'"},
        BadGate{"missing_why", with_pair(R"({"a": "fast-fast", "fail": 1e-3})"),
                "/default/pairs/0", "'why'"},
        BadGate{"empty_why", with_pair(R"({"a": "fast-fast", "why": "  "})"),
                "/default/pairs/0/why", "empty"},
        BadGate{"same_configuration", with_pair(R"({"a": "truth", "why": "x"})"),
                "/default/pairs/0/b", "two different configurations"},
        BadGate{"failpercent_range",
                with_pair(R"({"a": "fast-fast", "failpercent": 150, "why": "x"})"),
                "/default/pairs/0/failpercent", "[0, 100]"},
        BadGate{"negative_fail", with_pair(R"({"a": "fast-fast", "fail": -1, "why": "x"})"),
                "/default/pairs/0/fail", "expected a number in"},
        BadGate{"fractional_ulp", with_pair(R"({"a": "fast-fast", "fail-ulp": 1.5, "why": "x"})"),
                "/default/pairs/0/fail-ulp", "a whole number in [0, 4294967296], got 1.5"},
        BadGate{"ulp_over_range",
                with_pair(R"({"a": "fast-fast", "warn-ulp": 4294967297, "why": "x"})"),
                "/default/pairs/0/warn-ulp", "a whole number in [0, 4294967296]"},
        BadGate{"count_beyond_int64",
                with_pair(R"({"a": "fast-fast", "allow-failures": 18446744073709551615, "why": "x"})"),
                "/default/pairs/0/allow-failures", "a whole number in [0, 268435456]"},
        BadGate{"negative_count",
                with_pair(R"({"a": "fast-fast", "allow-coverage": -1, "why": "x"})"),
                "/default/pairs/0/allow-coverage", "got -1"},
        BadGate{"threshold_overflow",
                with_pair(R"({"a": "fast-fast", "hardfail": 1e999, "why": "x"})"),
                "line 1, column 93", "outside the range of a double"},
        BadGate{"duplicate_threshold",
                with_pair(R"({"a": "fast-fast", "fail": 1e-6, "fail": 1e30, "why": "x"})"),
                "/default/pairs/0/fail", "duplicate key 'fail'"},
        BadGate{"string_threshold",
                with_pair(R"({"a": "fast-fast", "fail": "1e-3", "why": "x"})"),
                "/default/pairs/0/fail", "expected a number"},
        BadGate{"hardfail_below_fail",
                with_pair(R"({"a": "fast-fast", "fail": 1e-3, "hardfail": 1e-4, "why": "x"})"),
                "/default/pairs/0/hardfail", "below fail"},
        BadGate{"duplicate_pair",
                with_pair(R"({"a": "fast-fast", "why": "x"}, {"a": "fast-fast", "why": "y"})"),
                "/default/pairs/1", "listed twice"},
        BadGate{"unknown_scene",
                R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": []},
                    "scenes": {"cubee": {"why": "s", "pairs": []}}})",
                "/scenes/cubee", "no scene 'cubee'"},
        BadGate{"scene_without_why",
                R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": []},
                    "scenes": {"cube": {"pairs": []}}})",
                "/scenes/cube", "'why'"},
        BadGate{"scene_without_pairs",
                R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": []},
                    "scenes": {"cube": {"why": "s"}}})",
                "/scenes/cube", "'pairs' or 'amend'"},
        BadGate{"amend_and_pairs",
                R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": []},
                    "scenes": {"cube": {"why": "s", "pairs": [], "amend": []}}})",
                "/scenes/cube/amend", "exclude each other"},
        BadGate{"amend_nothing",
                R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": [
                      {"a": "fast-fast", "why": "x"}]},
                    "scenes": {"cube": {"why": "s", "amend": [
                      {"a": "fast-fast", "b": "reference-53", "why": "y"}]}}})",
                "/scenes/cube/amend/0", "amends no default pair"},
        BadGate{"amend_in_default",
                R"({"version": 1, "why": "w", "default": {"why": "d", "amend": []}})",
                "/default/amend", "unknown key 'amend'"}),
    [](const ::testing::TestParamInfo<BadGate>& param_info) { return std::string(param_info.param.name); });

// "amend" keeps the default pairs and replaces the one with the same a and b, in its place.
TEST(HarnessGate, AmendReplacesOnlyTheDefaultPairsItLists) {
  const Gate gate = parse_gate(R"({"version": 1, "why": "w",
      "default": {"why": "d", "pairs": [
        {"a": "fast-accurate", "fail": 1e-5, "why": "x"},
        {"a": "fast-fast", "fail": 1e-4, "why": "y"},
        {"a": "reference-53", "fail": 0, "fail-ulp": 1, "why": "z"}]},
      "scenes": {"cube": {"why": "s", "amend": [
        {"a": "fast-fast", "fail": 1e-3, "why": "looser here"}]}}})",
                               "gate.json", kScenes);
  const auto& cube = gate.pairs_for("cube");
  ASSERT_EQ(cube.size(), 3u);
  EXPECT_EQ(cube[0].a, "fast-accurate");
  EXPECT_EQ(cube[0].thresholds.fail, 1e-5);
  EXPECT_EQ(cube[1].a, "fast-fast");
  EXPECT_EQ(cube[1].thresholds.fail, 1e-3);
  EXPECT_EQ(cube[1].why, "looser here");
  EXPECT_EQ(cube[1].pointer, "/scenes/cube/amend/0");
  EXPECT_EQ(cube[2].a, "reference-53");
  EXPECT_EQ(gate.pairs_for("sphere")[1].thresholds.fail, 1e-4);  // the default elsewhere
}

// The checked-in gate of the standard suite is valid against the suite's scenes.
TEST(HarnessGate, StandardSuiteGateIsValid) {
  const auto dir = testing::source_root() / "comparisons" / "scenes";
  const Suite suite = discover_suite(dir.string());
  std::vector<std::string> names;
  for (const auto& s : suite.scenes) names.push_back(s.name);
  const Gate gate = load_gate(suite.gate_path, names);
  EXPECT_FALSE(gate.defaults.pairs.empty());
  for (const auto& [scene, entry] : gate.scenes) EXPECT_FALSE(entry.pairs.empty()) << scene;
}

TEST(HarnessGate, MissingFileIsNamed) {
  try {
    load_gate("/nonexistent/gate.json", kScenes);
    FAIL();
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/gate.json");
  }
}

}  // namespace
}  // namespace shadeproof::harness
#endif
