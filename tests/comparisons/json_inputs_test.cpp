// Every JSON file the project reads — a scene, a gate file, a run's summary.json — goes
// through model::parse_json: the same defects are refused the same way at every entry point,
// with the position (line and column, or the JSON pointer of a duplicate key) and never with
// the text read.
#if __has_include("shadeproof/harness/gate.hpp")
#include "shadeproof/harness/gate.hpp"
#include "shadeproof/harness/summary_json.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/json_read.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace shadeproof {
namespace {

using namespace std::string_literals;

struct EntryPoint {
  const char* name;
  std::function<void(const std::string& text, const std::string& file)> read;
};

const EntryPoint kEntryPoints[] = {
    {"parse_json", [](const std::string& t, const std::string& f) { model::parse_json(t, f); }},
    {"scene", [](const std::string& t, const std::string& f) { model::parse_scene(t, f, "."); }},
    {"gate", [](const std::string& t, const std::string& f) { harness::parse_gate(t, f, {}); }},
    {"summary",
     [](const std::string& t, const std::string& f) { harness::summary_from_json(t, f); }},
};

struct BadJson {
  const char* name;
  std::string text;
  std::string where;    // line/column or pointer
  std::string problem;  // a part of the message
};

// "SECRET" stands for the content of a file named by mistake: it must never be printed.
const BadJson kBadJson[] = {
    {"duplicate_key", R"({"version": 1, "version": 2})", "/version", "duplicate key 'version'"},
    {"nested_duplicate", R"({"a": [{"fail": 1, "fail": 1e9}]})", "/a/0/fail", "duplicate key"},
    {"nul_byte", "{\"version\": 1}\0{\"SECRET\": 1}"s, "line 1, column 15", "NUL byte"},
    {"nul_in_string", "{\"a\": \"x\0SECRET\"}"s, "line 1, column 9", "NUL byte"},
    {"trailing_garbage", "{\"version\": 1}\n} SECRET", "line 2, column 1", "syntax error"},
    {"second_document", "{}\n{}", "line 2, column 1", "syntax error"},
    {"number_overflow", R"({"fail": 1e999})", "line 1, column 10", "outside the range of a double"},
    {"negative_overflow", R"({"fail": -1e999})", "line 1, column 10", "outside the range"},
    {"not_json", "SECRET-KEY-MATERIAL", "line 1, column 1", "syntax error"},
    {"bad_literal", "{\"a\": SECRETS}", "line 1, column 7", "invalid literal"},
    {"unterminated_string", "{\"a\": \"SECRET", "line 1, column 14", "missing closing quote"},
    {"control_character", "{\"a\": \"SE\tCRET\"}", "line 1, column 10", "control character"},
};

class JsonInputs : public ::testing::TestWithParam<std::tuple<EntryPoint, BadJson>> {};

TEST_P(JsonInputs, RefusedWithPositionNeverContent) {
  const auto& [entry, bad] = GetParam();
  try {
    entry.read(bad.text, "in/file.json");
    FAIL() << entry.name << " accepted " << bad.name;
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "in/file.json");
    EXPECT_EQ(e.where(), bad.where) << e.what();
    EXPECT_NE(e.problem().find(bad.problem), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("SECRET"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("last read"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryReader, JsonInputs, ::testing::Combine(::testing::ValuesIn(kEntryPoints),
                                                ::testing::ValuesIn(kBadJson)),
    [](const auto& param_info) {
      return std::string(std::get<0>(param_info.param).name) + "_" +
             std::get<1>(param_info.param).name;
    });

// A duplicate key would otherwise switch a gate off silently: nlohmann keeps the last value.
TEST(JsonInputs, GateWithDuplicateThresholdIsRefused) {
  const std::string gate = R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": [
    {"a": "fast-fast", "fail": 1e-6, "why": "x", "fail": 1e30}]}})";
  try {
    harness::parse_gate(gate, "gate.json", {});
    FAIL();
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.where(), "/default/pairs/0/fail");
  }
}

TEST(JsonInputs, AGateFileThatCannotBeReadIsNamedWithItsRole) {
  try {
    harness::load_gate("/nonexistent/gate.json", {});
    FAIL();
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/gate.json");
    EXPECT_NE(e.problem().find("cannot read the gate file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shadeproof
#endif
