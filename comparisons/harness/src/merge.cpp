// Merging shard reports: one summary from many, the scene folders copied beside it.
#include "shadeproof/harness/merge.hpp"

#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/reports.hpp"
#include "shadeproof/harness/runner.hpp"
#include "shadeproof/harness/summary_json.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

std::string summary_path(const std::string& dir) { return (fs::path(dir) / "summary.json").string(); }

bool same_configurations(const Summary& a, const Summary& b) {
  if (a.configurations.size() != b.configurations.size()) return false;
  for (std::size_t i = 0; i < a.configurations.size(); ++i) {
    if (a.configurations[i].name != b.configurations[i].name) return false;
  }
  return true;
}

}  // namespace

Summary merge_summaries(const std::vector<Summary>& shards, const std::vector<std::string>& dirs) {
  if (shards.empty()) throw model::InputError("--merge", "", "no shard directories given");
  Summary merged;
  const Summary& first = shards.front();
  merged.suite = first.suite;
  merged.gate = first.gate;
  merged.truth_bits = first.truth_bits;
  merged.configurations = first.configurations;
  merged.merged_from = dirs;
  std::map<std::string, std::size_t> owner;  // scene → shard index
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const Summary& s = shards[i];
    const std::string path = summary_path(dirs[i]);
    if (s.gate != first.gate) {
      throw model::InputError(path, "/gate", "gate " + s.gate + " differs from " + first.gate +
                                                 " of " + summary_path(dirs[0]));
    }
    if (s.truth_bits != first.truth_bits) {
      throw model::InputError(path, "/truth_bits", "truth precision differs from " + summary_path(dirs[0]));
    }
    if (!same_configurations(s, first)) {
      throw model::InputError(path, "/configurations", "configurations differ from " + summary_path(dirs[0]));
    }
    for (const SceneRecord& scene : s.scenes) {
      const auto [it, inserted] = owner.emplace(scene.name, i);
      if (!inserted) {
        throw model::InputError(path, "/scenes", "scene " + scene.name + " is also in " +
                                                     summary_path(dirs[it->second]));
      }
      merged.scenes.push_back(scene);
    }
  }
  std::sort(merged.scenes.begin(), merged.scenes.end(),
            [](const SceneRecord& a, const SceneRecord& b) { return a.name < b.name; });
  tally(merged);
  return merged;
}

int merge_reports(const std::vector<std::string>& dirs, const std::string& out_dir, bool plot) {
  std::vector<Summary> shards;
  for (const std::string& dir : dirs) {
    // By identity, both ways: the merged report writes into OUT and OUT/scenes/.
    if (model::is_within(out_dir, dir) || model::is_within(dir, out_dir)) {
      throw model::InputError("--out", out_dir,
                              "must not be, contain or lie inside the shard directory " + dir);
    }
    shards.push_back(read_summary(summary_path(dir)));
    check_shard_summary(shards.back(), summary_path(dir));
    for (const SceneRecord& scene : shards.back().scenes)
      check_scene_folder((fs::path(dir) / scene_folder(scene.name)).string());
  }
  Summary merged = merge_summaries(shards, dirs);
  create_output_directory(out_dir);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    for (const SceneRecord& scene : shards[i].scenes) {
      const fs::path from = fs::path(dirs[i]) / scene_folder(scene.name);
      if (!fs::exists(from)) continue;
      const fs::path to = fs::path(out_dir) / scene_folder(scene.name);
      fs::create_directories(to);
      fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  write_reports(out_dir, merged, plot);
  return merged.exit_code;
}

}  // namespace shadeproof::harness
