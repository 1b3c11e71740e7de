// summary.json writer and reader. Written with nlohmann::ordered_json so the key order is
// the order of the schema in docs/harness.md, and a diff of two summaries reads well.
#include "shadeproof/harness/summary_json.hpp"

#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/json_read.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace shadeproof::harness {
namespace {

using json = nlohmann::ordered_json;

json number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

json optional_number(const std::optional<double>& x) {
  return x ? number(*x) : json(nullptr);
}

json metrics_json(const Metrics& metrics) {
  json out = json::object();
  for (const auto& [key, value] : metrics) out[key] = number(value);
  return out;
}

json optional_count(const std::optional<std::uint64_t>& x) {
  return x ? json(*x) : json(nullptr);
}

json thresholds_json(const Thresholds& t) {
  return json{{"fail", number(t.fail)},
              {"failrelative", number(t.failrelative)},
              {"failpercent", number(t.failpercent)},
              {"hardfail", optional_number(t.hardfail)},
              {"fail-ulp", optional_count(t.fail_ulp)},
              {"warn", optional_number(t.warn)},
              {"warnrelative", number(t.warnrelative)},
              {"warnpercent", number(t.warnpercent)},
              {"hardwarn", optional_number(t.hardwarn)},
              {"warn-ulp", optional_count(t.warn_ulp)},
              {"allow-failures", t.allow_failures},
              {"allow-coverage", t.allow_coverage},
              {"floor", t.floor.empty() ? json(nullptr) : json(t.floor)},
              {"floor-factor", number(t.floor_factor)},
              {"floor-ulp", number(t.floor_ulp)},
              {"max-ratio", optional_number(t.max_ratio)},
              {"fail-steps", optional_number(t.fail_steps)},
              {"warn-steps", optional_number(t.warn_steps)}};
}

json render_json(const RenderRecord& r) {
  json out{{"configuration", r.configuration},
           {"status", status_name(r.status)},
           {"reason", r.reason},
           {"timing",
            {{"median", r.timing.median},
             {"min", r.timing.min},
             {"max", r.timing.max},
             {"repeats", r.timing.repeats}}},
           {"preview", r.preview},
           {"image", r.image}};
  out["error"] = r.error ? metrics_json(*r.error) : json(nullptr);
  out["error-against"] = r.error_against.empty() ? json(nullptr) : json(r.error_against);
  return out;
}

json pair_json(const PairRecord& p) {
  return json{{"a", p.a},
              {"b", p.b},
              {"verdict", verdict_name(p.verdict)},
              {"reason", p.reason},
              {"why", p.why},
              {"thresholds", thresholds_json(p.thresholds)},
              {"metrics", metrics_json(p.metrics)},
              {"failures", p.failures},
              {"warnings", p.warnings},
              {"heatmap", p.heatmap},
              {"coverage_mask", p.coverage_mask}};
}

// Reading: a thin checked accessor, so a hand-edited or truncated summary is refused with
// the pointer of the first bad field.
struct In {
  const std::string& file;
  [[noreturn]] void fail(const std::string& at, const std::string& problem) const {
    throw model::InputError(file, at.empty() ? "/" : at, problem);
  }
  const json& at(const json& object, const std::string& key, const std::string& where) const {
    if (!object.is_object()) fail(where, "expected an object");
    if (!object.contains(key)) fail(where, "missing key '" + key + "'");
    return object[key];
  }
  double num(const json& v, const std::string& where) const {
    if (v.is_number()) return v.get<double>();
    if (v == "inf") return std::numeric_limits<double>::infinity();
    if (v == "-inf") return -std::numeric_limits<double>::infinity();
    if (v == "nan") return std::numeric_limits<double>::quiet_NaN();
    fail(where, "expected a number");
  }
  // A whole number in lo..hi (a cast of 1e300 to int would be undefined).
  int integer(const json& v, const std::string& where, int lo, int hi) const {
    if (!v.is_number_integer() || v.get<double>() < lo || v.get<double>() > hi)
      fail(where, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return v.get<int>();
  }
  std::optional<double> opt(const json& v, const std::string& where) const {
    if (v.is_null()) return std::nullopt;
    return num(v, where);
  }
  std::string str(const json& v, const std::string& where) const {
    if (!v.is_string()) fail(where, "expected a string");
    return v.get<std::string>();
  }
  std::vector<std::string> strings(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "expected an array");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(str(v[i], where + "/" + std::to_string(i)));
    return out;
  }
  const json& array(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "expected an array");
    return v;
  }
  Metrics metrics(const json& v, const std::string& where) const {
    if (!v.is_object()) fail(where, "expected an object");
    Metrics out;
    for (const auto& [key, value] : v.items()) out[key] = num(value, where + "/" + key);
    return out;
  }
};

Verdict parse_verdict(const In& in, const std::string& text, const std::string& where) {
  for (Verdict v : {Verdict::pass, Verdict::warn, Verdict::fail, Verdict::skipped}) {
    if (text == verdict_name(v)) return v;
  }
  in.fail(where, "unknown verdict '" + text + "'");
}

RenderStatus parse_status(const In& in, const std::string& text, const std::string& where) {
  for (RenderStatus s : {RenderStatus::rendered, RenderStatus::skipped, RenderStatus::failed}) {
    if (text == status_name(s)) return s;
  }
  in.fail(where, "unknown status '" + text + "'");
}

Thresholds read_thresholds(const In& in, const json& v, const std::string& w) {
  auto field = [&](const char* key) -> const json& { return in.at(v, key, w); };
  auto num = [&](const char* key) { return in.num(field(key), w + "/" + key); };
  auto opt = [&](const char* key) { return in.opt(field(key), w + "/" + key); };
  auto count = [&](const char* key) -> std::optional<std::uint64_t> {
    const json& x = field(key);
    if (x.is_null()) return std::nullopt;
    if (!x.is_number_unsigned()) in.fail(w + "/" + key, "expected a non-negative integer");
    return x.get<std::uint64_t>();
  };
  Thresholds t;
  t.fail = num("fail");
  t.failrelative = num("failrelative");
  t.failpercent = num("failpercent");
  t.hardfail = opt("hardfail");
  t.fail_ulp = count("fail-ulp");
  t.warn = opt("warn");
  t.warnrelative = num("warnrelative");
  t.warnpercent = num("warnpercent");
  t.hardwarn = opt("hardwarn");
  t.warn_ulp = count("warn-ulp");
  t.allow_failures = count("allow-failures").value_or(0);
  t.allow_coverage = count("allow-coverage").value_or(0);
  // The floor-ratio keys came later: a summary without them has no ratio pair.
  if (v.contains("floor") && !v["floor"].is_null()) t.floor = in.str(v["floor"], w + "/floor");
  if (v.contains("floor-factor")) t.floor_factor = num("floor-factor");
  if (v.contains("floor-ulp")) t.floor_ulp = num("floor-ulp");
  if (v.contains("max-ratio")) t.max_ratio = opt("max-ratio");
  // So did the steps keys: a summary without them has no steps pair.
  if (v.contains("fail-steps")) t.fail_steps = opt("fail-steps");
  if (v.contains("warn-steps")) t.warn_steps = opt("warn-steps");
  return t;
}

RenderRecord read_render(const In& in, const json& v, const std::string& w) {
  RenderRecord r;
  r.configuration = in.str(in.at(v, "configuration", w), w + "/configuration");
  r.status = parse_status(in, in.str(in.at(v, "status", w), w + "/status"), w + "/status");
  r.reason = in.str(in.at(v, "reason", w), w + "/reason");
  const json& t = in.at(v, "timing", w);
  r.timing.median = in.num(in.at(t, "median", w + "/timing"), w + "/timing/median");
  r.timing.min = in.num(in.at(t, "min", w + "/timing"), w + "/timing/min");
  r.timing.max = in.num(in.at(t, "max", w + "/timing"), w + "/timing/max");
  r.timing.repeats = in.integer(in.at(t, "repeats", w + "/timing"), w + "/timing/repeats", 0, 1000);
  r.preview = in.str(in.at(v, "preview", w), w + "/preview");
  r.image = in.str(in.at(v, "image", w), w + "/image");
  const json& error = in.at(v, "error", w);
  if (!error.is_null()) r.error = in.metrics(error, w + "/error");
  // Came later: a summary without it measured every error against the truth.
  if (v.contains("error-against")) {
    const json& against = v["error-against"];
    if (against.is_null()) {
      r.error_against.clear();
    } else {
      r.error_against = in.str(against, w + "/error-against");
      if (r.error_against != "truth" && r.error_against != "reference-raycast")
        in.fail(w + "/error-against", "expected \"truth\", \"reference-raycast\" or null");
    }
  }
  return r;
}

PairRecord read_pair(const In& in, const json& v, const std::string& w) {
  PairRecord p;
  p.a = in.str(in.at(v, "a", w), w + "/a");
  p.b = in.str(in.at(v, "b", w), w + "/b");
  p.verdict = parse_verdict(in, in.str(in.at(v, "verdict", w), w + "/verdict"), w + "/verdict");
  p.reason = in.str(in.at(v, "reason", w), w + "/reason");
  p.why = in.str(in.at(v, "why", w), w + "/why");
  p.thresholds = read_thresholds(in, in.at(v, "thresholds", w), w + "/thresholds");
  p.metrics = in.metrics(in.at(v, "metrics", w), w + "/metrics");
  p.failures = in.strings(in.at(v, "failures", w), w + "/failures");
  p.warnings = in.strings(in.at(v, "warnings", w), w + "/warnings");
  p.heatmap = in.str(in.at(v, "heatmap", w), w + "/heatmap");
  p.coverage_mask = in.str(in.at(v, "coverage_mask", w), w + "/coverage_mask");
  return p;
}

SceneRecord read_scene(const In& in, const json& v, const std::string& w) {
  SceneRecord s;
  s.name = in.str(in.at(v, "name", w), w + "/name");
  s.file = in.str(in.at(v, "file", w), w + "/file");
  s.width = in.integer(in.at(v, "width", w), w + "/width", 0, 1 << 20);
  s.height = in.integer(in.at(v, "height", w), w + "/height", 0, 1 << 20);
  s.error = in.str(in.at(v, "error", w), w + "/error");
  s.plot = in.str(in.at(v, "plot", w), w + "/plot");
  s.verdict = parse_verdict(in, in.str(in.at(v, "verdict", w), w + "/verdict"), w + "/verdict");
  const json& renders = in.array(in.at(v, "renders", w), w + "/renders");
  for (std::size_t i = 0; i < renders.size(); ++i) {
    s.renders.push_back(read_render(in, renders[i], w + "/renders/" + std::to_string(i)));
  }
  const json& pairs = in.array(in.at(v, "pairs", w), w + "/pairs");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    s.pairs.push_back(read_pair(in, pairs[i], w + "/pairs/" + std::to_string(i)));
  }
  return s;
}

}  // namespace

std::string summary_to_json(const Summary& s) {
  json out{{"schema", s.schema},
           {"suite", s.suite},
           {"gate", s.gate},
           {"truth_bits", s.truth_bits},
           {"shard", s.shard},
           {"merged_from", s.merged_from}};
  json configurations = json::array();
  for (const auto& c : s.configurations) {
    configurations.push_back({{"name", c.name}, {"label", c.label}});
  }
  out["configurations"] = configurations;
  out["totals"] = {{"scenes", s.totals.scenes}, {"pairs", s.totals.pairs},
                   {"passed", s.totals.passed}, {"warned", s.totals.warned},
                   {"failed", s.totals.failed}, {"skipped", s.totals.skipped}};
  out["exit_code"] = s.exit_code;
  out["plot"] = s.plot;
  out["plot_message"] = s.plot_message;
  json scenes = json::array();
  for (const SceneRecord& scene : s.scenes) {
    json renders = json::array();
    for (const auto& r : scene.renders) renders.push_back(render_json(r));
    json pairs = json::array();
    for (const auto& p : scene.pairs) pairs.push_back(pair_json(p));
    scenes.push_back({{"name", scene.name},
                      {"file", scene.file},
                      {"width", scene.width},
                      {"height", scene.height},
                      {"verdict", verdict_name(scene.verdict)},
                      {"error", scene.error},
                      {"plot", scene.plot},
                      {"renders", renders},
                      {"pairs", pairs}});
  }
  out["scenes"] = scenes;
  return out.dump(2) + "\n";
}

Summary summary_from_json(const std::string& text, const std::string& path) {
  const json v(model::parse_json(text, path));
  const In in{path};
  Summary s;
  s.schema = in.integer(in.at(v, "schema", ""), "/schema", 0, 1 << 20);
  if (s.schema != 1) in.fail("/schema", "unsupported schema " + std::to_string(s.schema));
  s.suite = in.str(in.at(v, "suite", ""), "/suite");
  s.gate = in.str(in.at(v, "gate", ""), "/gate");
  s.truth_bits = in.integer(in.at(v, "truth_bits", ""), "/truth_bits", 0, 1 << 20);
  s.shard = in.str(in.at(v, "shard", ""), "/shard");
  s.merged_from = in.strings(in.at(v, "merged_from", ""), "/merged_from");
  const json& configurations = in.array(in.at(v, "configurations", ""), "/configurations");
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const std::string w = "/configurations/" + std::to_string(i);
    s.configurations.push_back({in.str(in.at(configurations[i], "name", w), w + "/name"),
                                in.str(in.at(configurations[i], "label", w), w + "/label")});
  }
  s.plot = in.str(in.at(v, "plot", ""), "/plot");
  s.plot_message = in.str(in.at(v, "plot_message", ""), "/plot_message");
  const json& scenes = in.array(in.at(v, "scenes", ""), "/scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    s.scenes.push_back(read_scene(in, scenes[i], "/scenes/" + std::to_string(i)));
  }
  tally(s);
  return s;
}

void write_summary(const std::string& path, const Summary& summary) {
  write_text_file(path, summary_to_json(summary));
}

Summary read_summary(const std::string& path) {
  return summary_from_json(read_text_file(path), path);
}

}  // namespace shadeproof::harness
