// A suite: a directory of scene files (*.json) and one gate file (gate.json) beside them.
#pragma once

#include <string>
#include <vector>

namespace shadeproof::harness {

struct SuiteScene {
  std::string name;  // the file name without ".json": the scene's identity in reports
  std::string path;  // the scene file
};

struct Suite {
  std::string dir;
  std::string gate_path;
  std::vector<SuiteScene> scenes;  // sorted by name (byte order)
};

// Every *.json in `dir` except the gate file, sorted by name. `gate_path` empty means
// dir/gate.json. Throws model::InputError when the directory or the gate file is missing,
// or the suite has no scene.
Suite discover_suite(const std::string& dir, const std::string& gate_path = {});

// --shard I/N: 1 ≤ I ≤ N. Scene k (0-based in name order) belongs to shard I when
// k mod N = I − 1, so the N shards partition the suite, each in a fixed, replayable way.
struct Shard {
  int index = 1;
  int count = 1;
  bool whole() const { return count == 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
Shard parse_shard(const std::string& text);  // throws InputError("--shard", text, problem)
std::vector<SuiteScene> shard_scenes(const std::vector<SuiteScene>& scenes, const Shard& shard);

}  // namespace shadeproof::harness
