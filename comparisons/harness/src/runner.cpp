// The suite run: validate everything, then per scene render every configuration, compare
// each with the truth and every gated pair, and write the reports.
#include "shadeproof/harness/runner.hpp"

#include "shadeproof/harness/backends.hpp"
#include "shadeproof/harness/command_backend.hpp"
#include "shadeproof/harness/configuration.hpp"
#include "shadeproof/harness/gate.hpp"
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/pair_compare.hpp"
#include "shadeproof/harness/progress.hpp"
#include "shadeproof/harness/reports.hpp"
#include "shadeproof/harness/reuse.hpp"
#include "shadeproof/harness/suite.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/png_io.hpp"
#include "shadeproof/model/scene_io.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kBackendNames = {"reference", "fast", "cmd", "povray", "mesa"};

void check_required(const std::vector<std::string>& required, const RunOptions& options,
                    const std::vector<Configuration>& configurations) {
  for (const std::string& name : required) {
    if (std::find(kBackendNames.begin(), kBackendNames.end(), name) == kBackendNames.end()) {
      throw model::InputError("--require", name,
                              "unknown backend (expected reference, fast, cmd, povray, mesa)");
    }
    if (!backend_in_build(name)) {
      throw model::BackendUnavailable(name + " is required (--require) but not in this build");
    }
    std::string why;
    if (name == "povray" && !povray_available(options.povray_executable, &why)) {
      throw model::BackendUnavailable("povray is required (--require) but unavailable: " + why);
    }
    if (name == "mesa") {  // every driver the run uses (llvmpipe when it uses none)
      std::set<std::string> drivers;
      for (const Configuration& c : configurations)
        if (c.backend == BackendKind::mesa) drivers.insert(c.gl_driver);
      if (drivers.empty()) drivers.insert("llvmpipe");
      for (const std::string& driver : drivers) {
        if (!mesa_available(driver, &why))
          throw model::BackendUnavailable("mesa (" + driver +
                                          ") is required (--require) but unavailable: " + why);
      }
    }
    if (name == "cmd") {  // every program given with --backend can be started
      bool any = false;
      for (const Configuration& c : configurations) {
        if (c.backend != BackendKind::command) continue;
        any = true;
        if (!program_startable(split_command(c.command).front(), &why)) {
          throw model::BackendUnavailable(c.name + " is required (--require cmd) but cannot be "
                                          "started: " + why);
        }
      }
      if (!any) {
        throw model::BackendUnavailable(
            "cmd is required (--require) but no --backend 'cmd:PROGRAM …' was given");
      }
    }
  }
}

struct Rendered {
  const RenderRecord* record = nullptr;
  const model::Image* image = nullptr;
};

// The pair's verdict before any pixel is looked at: skipped or failed because of a render.
bool settle_without_images(PairRecord& pair, const std::map<std::string, Rendered>& rendered) {
  std::vector<std::string> names{pair.b, pair.a};
  if (!pair.thresholds.floor.empty()) names.insert(names.begin() + 1, pair.thresholds.floor);
  // A failed render fails the pair even when another of its renders is missing or skipped
  // (POV-Ray crashed, so reference-raycast was not rendered): never hidden as a skip.
  for (const std::string& name : names) {
    const auto it = rendered.find(name);
    if (it != rendered.end() && it->second.record->status == RenderStatus::failed) {
      pair.verdict = Verdict::fail;
      pair.failures.push_back(name + " failed to render: " + it->second.record->reason);
    }
  }
  if (pair.verdict == Verdict::fail) return true;
  for (const std::string& name : names) {
    const auto it = rendered.find(name);
    if (it == rendered.end()) {
      pair.verdict = Verdict::skipped;
      pair.reason = name + " is not in this run (--backends)";
      return true;
    }
    const RenderRecord& r = *it->second.record;
    if (r.status == RenderStatus::skipped) {
      pair.verdict = Verdict::skipped;
      pair.reason = name + " skipped: " + r.reason;
      return true;
    }
  }
  if (!comparison_available()) {
    pair.verdict = Verdict::skipped;
    pair.reason = "this build has no comparison library";
    return true;
  }
  return false;
}

// Whether any gated pair of the scene names the configuration.
bool gated(const Gate& gate, const std::string& scene, const std::string& name) {
  const auto& pairs = gate.pairs_for(scene);
  return std::any_of(pairs.begin(), pairs.end(), [&](const PairGate& p) {
    return p.a == name || p.b == name || p.thresholds.floor == name;
  });
}

const RenderRecord* record_of(const std::vector<RenderRecord>& renders, const std::string& name) {
  for (const RenderRecord& r : renders)
    if (r.configuration == name) return &r;
  return nullptr;
}

// Facts of the run the scenes share: the external backends' availability is checked once
// (POV-Ray ~0.7 s, each Mesa driver ~0.1 s).
struct RunContext {
  bool with_povray = false;
  std::map<std::string, std::string> unavailable;  // configuration name → why
};

// reference-raycast beside POV-Ray: rendered only for scenes with a povray pair that POV-Ray
// rendered; for scenes that need raycast anyway it is the truth itself. Returns true when it
// settled the record (skipped, or the truth's image taken).
bool settle_raycast(RenderRecord& record, const SuiteScene& entry, const model::Scene& loaded,
                    const Gate& gate, const std::vector<RenderRecord>& renders,
                    std::map<std::string, model::Image>& images) {
  if (!gated(gate, entry.name, "povray") && !gated(gate, entry.name, "reference-raycast")) {
    record.reason = "rendered only for scenes with a povray pair";
    return true;
  }
  const RenderRecord* pov = record_of(renders, "povray");
  if (pov && pov->status != RenderStatus::rendered) {
    record.reason = "povray " + std::string(status_name(pov->status)) + ": " + pov->reason;
    return true;
  }
  const RenderRecord* truth = record_of(renders, "truth");
  const auto truth_image = images.find("truth");
  if (model::needs_raycast(loaded) && truth && truth_image != images.end()) {
    record.status = RenderStatus::rendered;
    record.reason = "the truth (the scene needs raycast visibility)";
    record.timing = truth->timing;
    record.preview = truth->preview;
    record.image = truth->image;
    images.emplace("reference-raycast", truth_image->second);
    return true;
  }
  return false;
}

SceneRecord run_scene(const SuiteScene& entry, const model::Scene& loaded,
                      const std::vector<Configuration>& configurations, const Gate& gate,
                      const RunOptions& options, const RunContext& context,
                      Progress& progress) {
  SceneRecord scene;
  scene.name = entry.name;
  scene.file = entry.path;
  scene.width = loaded.camera.width;
  scene.height = loaded.camera.height;
  const std::string folder = scene_folder(entry.name);
  fs::create_directories(fs::path(options.out_dir) / folder);
  auto out_path = [&](const std::string& file) {
    return (fs::path(options.out_dir) / folder / file).string();
  };

  std::map<std::string, model::Image> images;
  scene.renders.reserve(configurations.size());
  for (const Configuration& c : configurations) {
    RenderRecord record;
    record.configuration = c.name;
    progress.start_render(entry.name, c.name);
    if (!backend_in_build(c.backend)) {
      record.reason = std::string("unavailable: this build has no ") + backend_name(c.backend) +
                      " backend";
    } else if (const auto it = context.unavailable.find(c.name); it != context.unavailable.end()) {
      record.reason = "unavailable: " + it->second;
    } else if (c.name == "reference-raycast" && context.with_povray &&
               settle_raycast(record, entry, loaded, gate, scene.renders, images)) {
      // skipped, or the truth's image
    } else {
      const std::string key = options.keep_images || !options.reuse_dir.empty()
                                  ? render_key(entry.path, c)
                                  : std::string();
      std::string not_reused;
      std::optional<Reused> reused;
      if (!options.reuse_dir.empty()) {
        reused = find_reusable(options.reuse_dir, entry.name, c, key, &not_reused);
      }
      RenderOutcome outcome;
      if (reused) {
        outcome.status = RenderStatus::rendered;
        outcome.reason = "reused from " + options.reuse_dir;
        outcome.timing = reused->timing;
        outcome.image = std::move(reused->image);
      } else {
        RenderRequest request;
        request.scene = &loaded;
        request.scene_path = entry.path;
        request.output_path = out_path(c.name + ".exr");
        request.repeat = options.repeat;
        request.threads = options.threads;
        request.time_limit_seconds = options.command_time_limit;
        request.povray_executable = options.povray_executable;
        outcome = render_configuration(c, request);
        if (!options.reuse_dir.empty() && c.backend == BackendKind::reference &&
            outcome.reason.empty()) {
          outcome.reason = "not reused: " + not_reused;
        }
      }
      record.status = outcome.status;
      record.reason = outcome.reason;
      record.timing = outcome.timing;
      if (outcome.status == RenderStatus::rendered) {
        record.preview = folder + "/" + c.name + ".png";
        model::write_preview_png(out_path(c.name + ".png"), outcome.image);
        if (options.keep_images) {
          record.image = folder + "/" + c.name + ".exr";
          outcome.image.metadata["shadeproof:scene"] = entry.path;
          outcome.image.metadata["shadeproof:configuration"] = c.name;
          stamp_for_reuse(outcome.image, key, outcome.timing);
          model::write_exr(out_path(c.name + ".exr"), outcome.image);
        } else if (c.backend == BackendKind::command) {
          fs::remove(out_path(c.name + ".exr"));
        }
        images.emplace(c.name, std::move(outcome.image));
      }
    }
    progress.end_render(record);
    scene.renders.push_back(std::move(record));
  }

  std::map<std::string, Rendered> rendered;
  for (const RenderRecord& r : scene.renders) {
    const auto it = images.find(r.configuration);
    rendered[r.configuration] = {&r, it == images.end() ? nullptr : &it->second};
  }

  // Error against the truth of the same visibility, for the error-versus-time table and plot
  // (no thresholds: the figures only). POV-Ray traces rays: it is measured against
  // reference-raycast, the truth in raycast visibility (against the raster truth its
  // silhouettes alone would make its error ~1, which says nothing of its shading).
  for (RenderRecord& r : scene.renders) {
    const bool truth_itself = r.configuration == "truth" || r.configuration == "reference-raycast";
    if (truth_itself) r.error_against.clear();
    else if (r.configuration == "povray") r.error_against = "reference-raycast";
    const auto it = images.find(r.configuration);
    const auto truth = images.find(r.error_against);
    if (truth_itself || it == images.end() || truth == images.end() || !comparison_available())
      continue;
    r.error = compare_pair(truth->second, it->second, Thresholds{}).metrics;
  }

  for (const PairGate& gated : gate.pairs_for(entry.name)) {
    PairRecord pair;
    pair.a = canonical_name(gated.a, options.truth_bits);
    pair.b = canonical_name(gated.b, options.truth_bits);
    pair.thresholds = gated.thresholds;
    if (!pair.thresholds.floor.empty()) {
      pair.thresholds.floor = canonical_name(pair.thresholds.floor, options.truth_bits);
    }
    pair.why = gated.why;
    if (pair.a == pair.b) {
      pair.reason = "both name the same configuration at truth precision " +
                    std::to_string(options.truth_bits);
    } else if (!settle_without_images(pair, rendered)) {
      const std::string stem = pair.a + "--" + pair.b;
      const model::Image& b = *rendered.at(pair.b).image;
      const model::Image& a = *rendered.at(pair.a).image;
      PairOutcome outcome =
          pair.thresholds.floor.empty()
              ? compare_pair(b, a, pair.thresholds, out_path(stem + ".heat.png"),
                             out_path(stem + ".mask.png"))
              : compare_floor_ratio_pair(b, a, *rendered.at(pair.thresholds.floor).image,
                                         pair.thresholds, out_path(stem + ".heat.png"),
                                         out_path(stem + ".mask.png"));
      pair.verdict = outcome.verdict;
      pair.metrics = std::move(outcome.metrics);
      pair.failures = std::move(outcome.failures);
      pair.warnings = std::move(outcome.warnings);
      pair.heatmap = folder + "/" + stem + ".heat.png";
      pair.coverage_mask = folder + "/" + stem + ".mask.png";
    }
    scene.pairs.push_back(std::move(pair));
  }
  return scene;
}

// --out and the suite never overlap in a way that could overwrite an input: --out is not the
// suite folder and does not contain it, no file the run reads lies inside --out, and --out is
// not the --reuse folder, whose kept renders it would replace (compared by file identity, so
// no spelling of a path gets around it).
void check_out_dir(const std::string& out_dir, const std::string& suite_dir,
                   const std::vector<std::string>& inputs, const std::string& reuse_dir) {
  std::error_code error;
  if (!reuse_dir.empty() && fs::equivalent(reuse_dir, out_dir, error)) {
    throw model::InputError("--out", out_dir,
                            "is the --reuse folder (its kept renders are inputs of the run)");
  }
  if (model::is_within(suite_dir, out_dir)) {
    throw model::InputError("--out", out_dir,
                            "is or contains the suite folder " + suite_dir +
                                " (its reports would overwrite the suite's files)");
  }
  for (const std::string& input : inputs) {
    if (model::is_within(input, out_dir)) {
      throw model::InputError("--out", out_dir,
                              "contains " + input + ", an input of the run (it could be "
                              "overwritten)");
    }
  }
}

}  // namespace

std::string scene_folder(const std::string& scene) { return "scenes/" + scene; }

int run_suite(const RunOptions& options) {
  const Suite suite = discover_suite(options.suite_dir, options.gate_path);
  std::vector<std::string> names;
  for (const SuiteScene& s : suite.scenes) names.push_back(s.name);
  const Gate gate = load_gate(suite.gate_path, names);
  std::vector<Configuration> configurations =
      make_configurations(options.backends, options.truth_bits, options.commands);
  // reference-raycast last: whether it is rendered depends on POV-Ray's render of the scene.
  std::stable_partition(configurations.begin(), configurations.end(),
                        [](const Configuration& c) { return c.name != "reference-raycast"; });
  check_required(options.require, options, configurations);
  Shard shard;
  if (!options.shard.empty()) shard = parse_shard(options.shard);
  if (options.repeat < 1) throw model::InputError("--repeat", std::to_string(options.repeat), "must be ≥ 1");
  if (!options.reuse_dir.empty() && !fs::is_directory(options.reuse_dir)) {
    throw model::InputError("--reuse", options.reuse_dir, "no such directory (an earlier run's --out)");
  }
  const std::vector<SuiteScene> scenes = shard_scenes(suite.scenes, shard);
  // Every scene of the shard is loaded and validated before anything is rendered.
  model::LoadOptions load_options;
  if (!options.allow_outside_paths) load_options.confine_dir = suite.dir;
  std::vector<model::Scene> loaded;
  std::vector<std::string> inputs{suite.gate_path};
  for (const SuiteScene& s : scenes) {
    model::LoadStats stats;
    loaded.push_back(model::load_scene(s.path, load_options, &stats));
    inputs.insert(inputs.end(), stats.files.begin(), stats.files.end());
  }
  check_out_dir(options.out_dir, suite.dir, inputs, options.reuse_dir);

  create_output_directory(options.out_dir);

  Summary summary;
  summary.suite = options.suite_dir;
  summary.gate = suite.gate_path;
  summary.truth_bits = options.truth_bits;
  summary.shard = options.shard.empty() ? "" : shard.text();
  for (const Configuration& c : configurations) summary.configurations.push_back({c.name, c.label});

  RunContext context;
  context.with_povray = std::any_of(configurations.begin(), configurations.end(),
                                    [](const Configuration& c) { return c.backend == BackendKind::povray; });
  // Each driver checked once; the report's label of a Mesa configuration names the OpenGL
  // implementation that drew it (GL_RENDERER, GL_VERSION).
  std::map<std::string, std::pair<bool, std::string>> drivers;
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const Configuration& c = configurations[i];
    if (!backend_in_build(c.backend)) continue;
    std::string why;
    if (c.backend == BackendKind::povray &&
        !povray_available(options.povray_executable, &why))
      context.unavailable[c.name] = why;
    if (c.backend == BackendKind::mesa) {
      if (!drivers.count(c.gl_driver)) {
        const bool ok = mesa_available(c.gl_driver, &why);
        drivers[c.gl_driver] = {ok, why};
      }
      const auto& [ok, text] = drivers[c.gl_driver];
      if (!ok) context.unavailable[c.name] = text;
      else summary.configurations[i].label += " (" + text + ")";
    }
  }

  Progress progress(options.progress, scenes.size() * configurations.size());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    progress.start_scene(i, scenes.size(), scenes[i].name);
    summary.scenes.push_back(run_scene(scenes[i], loaded[i], configurations, gate, options, context, progress));
  }
  progress.finish();
  tally(summary);
  write_reports(options.out_dir, summary, options.plot);
  return summary.exit_code;
}

}  // namespace shadeproof::harness
