// Gate file parsing and validation. Every refusal names the file, the JSON pointer and the
// problem, so that a typo in a threshold is found before an hour of rendering.
#include "shadeproof/harness/gate.hpp"

#include "shadeproof/harness/configuration.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/json_read.hpp"
#include "shadeproof/model/number_range.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string_view>

namespace shadeproof::harness {
namespace {

using nlohmann::json;

// RFC 6901: '~' → "~0", '/' → "~1".
std::string pointer_token(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw model::InputError(file, pointer.empty() ? "/" : pointer, problem);
  }

  void expect_keys(const json& value, const std::string& pointer,
                   std::initializer_list<std::string_view> allowed) const {
    if (!value.is_object()) fail(pointer, "expected an object");
    for (const auto& [key, unused] : value.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string known;
      for (auto name : allowed) known += (known.empty() ? "" : ", ") + std::string(name);
      fail(pointer + "/" + pointer_token(key),
           "unknown key '" + key + "' (expected one of: " + known + ")");
    }
  }

  std::string string(const json& value, const std::string& pointer) const {
    if (!value.is_string()) fail(pointer, "expected a string");
    return value.get<std::string>();
  }

  std::string why(const json& object, const std::string& pointer) const {
    if (!object.contains("why")) fail(pointer, "missing required key 'why' (the reasoning)");
    std::string text = string(object["why"], pointer + "/why");
    if (text.find_first_not_of(" \t\n") == std::string::npos) {
      fail(pointer + "/why", "must say why (empty)");
    }
    return text;
  }

  // A number in `range` (model::NumberRange: the ranges `shadeproof compare` takes too).
  double number(const json& value, const std::string& pointer,
                const model::NumberRange& range) const {
    if (!value.is_number()) fail(pointer, "expected " + range.text());
    const double x = value.get<double>();
    if (!range.contains(x)) {
      std::ostringstream problem;
      problem << "expected " << range.text() << ", got " << value.dump();
      fail(pointer, problem.str());
    }
    return x;
  }

  // A count: a whole number in `range` (a JSON integer, so that 2^64 − 1 is not rounded).
  std::uint64_t count(const json& value, const std::string& pointer,
                      const model::NumberRange& range) const {
    const bool whole = value.is_number_unsigned() ||
                       (value.is_number_integer() && value.get<std::int64_t>() >= 0);
    if (!whole || !range.contains(static_cast<double>(value.get<std::uint64_t>())))
      fail(pointer, "expected " + range.text() + ", got " + value.dump());
    return value.get<std::uint64_t>();
  }
};


Thresholds read_thresholds(const Reader& in, const json& pair, const std::string& pointer) {
  Thresholds t;
  auto at = [&](const char* key) { return pointer + "/" + key; };
  auto number = [&](const char* key, const model::NumberRange& range) {
    return in.number(pair[key], at(key), range);
  };
  auto count = [&](const char* key) {
    const bool ulps = std::string_view(key).ends_with("-ulp");
    return in.count(pair[key], at(key), ulps ? model::kUlpRange : model::kPixelCountRange);
  };
  const model::NumberRange& any = model::kColourThreshold;  // ≥ 0, inf never reached in JSON
  const model::NumberRange& percent = model::kPercentRange;
  if (pair.contains("fail")) t.fail = number("fail", any);
  if (pair.contains("failrelative")) t.failrelative = number("failrelative", any);
  if (pair.contains("failpercent")) t.failpercent = number("failpercent", percent);
  if (pair.contains("hardfail")) t.hardfail = number("hardfail", any);
  if (pair.contains("fail-ulp")) t.fail_ulp = count("fail-ulp");
  if (pair.contains("warn")) t.warn = number("warn", any);
  if (pair.contains("warnrelative")) t.warnrelative = number("warnrelative", any);
  if (pair.contains("warnpercent")) t.warnpercent = number("warnpercent", percent);
  if (pair.contains("hardwarn")) t.hardwarn = number("hardwarn", any);
  if (pair.contains("warn-ulp")) t.warn_ulp = count("warn-ulp");
  if (pair.contains("allow-failures")) t.allow_failures = count("allow-failures");
  if (pair.contains("allow-coverage")) t.allow_coverage = count("allow-coverage");
  if (pair.contains("fail-steps")) {
    for (const char* key : {"fail", "failrelative", "fail-ulp", "warn", "warnrelative",
                            "warn-ulp", "floor"}) {
      if (pair.contains(key)) {
        in.fail(at(key), std::string("'") + key +
                             "' does not apply to a pair with 'fail-steps': it is judged in a's "
                             "own output steps alone");
      }
    }
    t.fail_steps = number("fail-steps", any);
    if (pair.contains("warn-steps")) {
      t.warn_steps = number("warn-steps", any);
      if (*t.warn_steps > *t.fail_steps)
        in.fail(at("warn-steps"), "warn-steps is above fail-steps: nothing could warn without "
                                  "failing");
    }
  } else if (pair.contains("warn-steps")) {
    in.fail(at("warn-steps"), "'warn-steps' needs 'fail-steps'");
  }
  if (pair.contains("floor")) {
    for (const char* key : {"fail", "failrelative", "failpercent", "hardfail", "fail-ulp", "warn",
                            "warnrelative", "warnpercent", "hardwarn", "warn-ulp"}) {
      if (pair.contains(key)) {
        in.fail(at(key), std::string("'") + key +
                             "' does not apply to a pair with 'floor': it is judged by "
                             "max-ratio alone");
      }
    }
    t.floor = in.string(pair["floor"], at("floor"));
    if (!pair.contains("max-ratio")) {
      in.fail(pointer, "missing required key 'max-ratio' (a pair with 'floor' is judged by it)");
    }
    t.max_ratio = number("max-ratio", any);
    if (*t.max_ratio <= 0) in.fail(at("max-ratio"), "max-ratio must be positive");
    if (pair.contains("floor-factor")) t.floor_factor = number("floor-factor", any);
    if (pair.contains("floor-ulp")) t.floor_ulp = number("floor-ulp", any);
    if (t.floor_factor == 0 && t.floor_ulp == 0) {
      in.fail(at("floor-ulp"), "floor-factor and floor-ulp are both 0: every error would fail");
    }
    return t;
  }
  for (const char* key : {"floor-factor", "floor-ulp", "max-ratio"}) {
    if (pair.contains(key)) in.fail(at(key), std::string("'") + key + "' needs 'floor'");
  }
  if (t.hardfail && *t.hardfail < t.fail) {
    in.fail(at("hardfail"), "hardfail is below fail: every failing pixel would fail hard");
  }
  if (t.warn && *t.warn > t.fail) {
    in.fail(at("warn"), "warn is above fail: nothing could warn without failing");
  }
  return t;
}

PairGate read_pair(const Reader& in, const json& pair, const std::string& pointer) {
  in.expect_keys(pair, pointer,
                 {"a", "b", "why", "fail", "failrelative", "failpercent", "hardfail", "fail-ulp",
                  "warn", "warnrelative", "warnpercent", "hardwarn", "warn-ulp",
                  "allow-failures", "allow-coverage", "floor", "floor-factor", "floor-ulp",
                  "max-ratio", "fail-steps", "warn-steps"});
  PairGate gate;
  gate.pointer = pointer;
  if (!pair.contains("a")) in.fail(pointer, "missing required key 'a' (a configuration)");
  gate.a = in.string(pair["a"], pointer + "/a");
  if (pair.contains("b")) gate.b = in.string(pair["b"], pointer + "/b");
  for (const auto& [key, name] : {std::pair{"/a", gate.a}, std::pair{"/b", gate.b}}) {
    if (!is_configuration_name(name)) {
      in.fail(pointer + key,
              "unknown configuration '" + name +
                  "' (expected truth, reference-<bits>, reference-f32in, fast-accurate, "
                  "fast-fast, cmd or cmd-<name>)");
    }
  }
  if (gate.a == gate.b) in.fail(pointer + "/b", "a pair compares two different configurations");
  gate.thresholds = read_thresholds(in, pair, pointer);
  if (const std::string& floor = gate.thresholds.floor; !floor.empty()) {
    if (!is_configuration_name(floor)) {
      in.fail(pointer + "/floor", "unknown configuration '" + floor + "'");
    }
    if (floor == gate.a || floor == gate.b) {
      in.fail(pointer + "/floor", "the floor must be a third configuration, not a or b");
    }
  }
  gate.why = in.why(pair, pointer);
  return gate;
}

// A list of pairs at `key` of `entry`, none of them twice.
std::vector<PairGate> read_pairs(const Reader& in, const json& entry, const std::string& pointer,
                                 const char* key) {
  const json& pairs = entry[key];
  if (!pairs.is_array()) in.fail(pointer + "/" + key, "expected an array");
  std::vector<PairGate> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string at = pointer + "/" + key + "/" + std::to_string(i);
    PairGate pair = read_pair(in, pairs[i], at);
    if (!seen.insert({pair.a, pair.b}).second) {
      in.fail(at, "the pair " + pair.a + " / " + pair.b + " is listed twice");
    }
    out.push_back(std::move(pair));
  }
  return out;
}

// The default entry has "pairs"; a scene's has "pairs" (its own, replacing the default's) or
// "amend" (the default pairs, each one listed here replaced by the entry of the same a and b).
SceneGate read_scene_gate(const Reader& in, const json& entry, const std::string& pointer,
                          const SceneGate* defaults) {
  if (defaults) in.expect_keys(entry, pointer, {"why", "pairs", "amend"});
  else in.expect_keys(entry, pointer, {"why", "pairs"});
  SceneGate gate;
  gate.why = in.why(entry, pointer);
  const bool amends = defaults && entry.contains("amend");
  if (amends && entry.contains("pairs"))
    in.fail(pointer + "/amend", "'amend' and 'pairs' exclude each other: 'pairs' replaces every "
                                "default pair, 'amend' those it lists");
  if (!amends && !entry.contains("pairs"))
    in.fail(pointer, defaults ? "missing required key 'pairs' or 'amend'"
                              : "missing required key 'pairs'");
  if (!amends) {
    gate.pairs = read_pairs(in, entry, pointer, "pairs");
    return gate;
  }
  gate.pairs = defaults->pairs;
  for (PairGate& pair : read_pairs(in, entry, pointer, "amend")) {
    const auto same = std::find_if(gate.pairs.begin(), gate.pairs.end(), [&](const PairGate& d) {
      return d.a == pair.a && d.b == pair.b;
    });
    if (same == gate.pairs.end())
      in.fail(pair.pointer, "amends no default pair: the default has no pair " + pair.a + " / " +
                                pair.b);
    *same = std::move(pair);
  }
  return gate;
}

Gate read_gate(const nlohmann::json& document, const std::string& path,
               const std::vector<std::string>& scene_names) {
  const Reader in{path};
  in.expect_keys(document, "", {"version", "why", "default", "scenes"});
  if (!document.contains("version") || document["version"] != 1) {
    in.fail("/version", "expected \"version\": 1");
  }
  Gate gate;
  gate.path = path;
  gate.why = in.why(document, "");
  if (!document.contains("default")) in.fail("", "missing required key 'default'");
  gate.defaults = read_scene_gate(in, document["default"], "/default", nullptr);
  if (document.contains("scenes")) {
    const json& scenes = document["scenes"];
    if (!scenes.is_object()) in.fail("/scenes", "expected an object");
    for (const auto& [name, entry] : scenes.items()) {
      const std::string at = "/scenes/" + pointer_token(name);
      if (std::find(scene_names.begin(), scene_names.end(), name) == scene_names.end()) {
        in.fail(at, "no scene '" + name + "' in the suite");
      }
      gate.scenes[name] = read_scene_gate(in, entry, at, &gate.defaults);
    }
  }
  return gate;
}

}  // namespace

const std::vector<PairGate>& Gate::pairs_for(const std::string& scene) const {
  const auto it = scenes.find(scene);
  return it == scenes.end() ? defaults.pairs : it->second.pairs;
}

Gate parse_gate(const std::string& text, const std::string& path,
                const std::vector<std::string>& scene_names) {
  return read_gate(model::parse_json(text, path), path, scene_names);
}

Gate load_gate(const std::string& path, const std::vector<std::string>& scene_names) {
  return parse_gate(model::read_input_file(path, model::kMaxJsonInputBytes, "the gate file"),
                    path, scene_names);
}

}  // namespace shadeproof::harness
