// `shadeproof report --merge`: the reports of the shards of one suite, as one.
#pragma once

#include "shadeproof/harness/results.hpp"

#include <string>
#include <vector>

namespace shadeproof::harness {

// The shards' summaries as one: scenes in name order, totals recomputed. Throws
// model::InputError naming the shard's summary.json when the shards do not belong together
// (another gate, truth precision or set of configurations) or a scene appears twice.
Summary merge_summaries(const std::vector<Summary>& shards, const std::vector<std::string>& dirs);

// A shard's summary is untrusted: throws model::InputError(path, JSON pointer, problem) for
// a scene or configuration name that cannot be a file name (model::file_name_problem) or a
// link (preview, image, heatmap, coverage_mask, plot) that is not a file of its scene folder.
void check_shard_summary(const Summary& summary, const std::string& path);
// Throws model::InputError naming the first symbolic link or special file in a shard's scene
// folder (or the folder itself when it is not a directory); a missing folder is fine.
void check_scene_folder(const std::string& folder);

// Reads DIR/summary.json of every shard, copies each shard's scene folders into out_dir,
// writes the merged reports there and returns their exit code (1 when any gate failed).
int merge_reports(const std::vector<std::string>& dirs, const std::string& out_dir, bool plot);

}  // namespace shadeproof::harness
