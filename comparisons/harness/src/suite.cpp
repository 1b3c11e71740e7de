// Suite discovery and sharding.
#include "shadeproof/harness/suite.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>

namespace shadeproof::harness {

namespace fs = std::filesystem;

Suite discover_suite(const std::string& dir, const std::string& gate_path) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    throw model::InputError(dir, "", "not a directory (--suite names the suite's folder)");
  }
  Suite suite;
  suite.dir = dir;
  suite.gate_path = gate_path.empty() ? (fs::path(dir) / "gate.json").string() : gate_path;
  if (const std::string problem = model::input_file_problem(suite.gate_path); !problem.empty()) {
    throw model::InputError(suite.gate_path, "",
                            "no gate file: " + problem + " (a suite needs one: docs/harness.md)");
  }
  const fs::path gate = fs::weakly_canonical(suite.gate_path, error);
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    // Hidden entries are no scenes: editors' lock files (.#a.json, often a dangling link).
    if (entry.path().filename().string().front() == '.') continue;
    if (fs::weakly_canonical(entry.path(), error) == gate) continue;
    const std::string path = entry.path().string();
    // A scene that cannot be read fails the run: a gate passing with fewer scenes is no pass.
    if (const std::string problem = model::input_file_problem(path); !problem.empty()) {
      throw model::InputError(path, "", "cannot read scene file: " + problem +
                                            " (every *.json in a suite is a scene)");
    }
    const std::string name = entry.path().stem().string();
    if (const std::string problem = model::file_name_problem(name); !problem.empty()) {
      throw model::InputError(path, "", "the scene name '" + name + "' (the file name without "
                                        ".json) cannot name its output folder: " + problem);
    }
    suite.scenes.push_back({name, path});
  }
  if (suite.scenes.empty()) throw model::InputError(dir, "", "no scene files (*.json)");
  std::sort(suite.scenes.begin(), suite.scenes.end(),
            [](const SuiteScene& a, const SuiteScene& b) { return a.name < b.name; });
  return suite;
}

Shard parse_shard(const std::string& text) {
  Shard shard;
  const auto slash = text.find('/');
  auto read = [&](std::string_view part, int& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return error == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view whole(text);
  if (slash == std::string::npos || !read(whole.substr(0, slash), shard.index) ||
      !read(whole.substr(slash + 1), shard.count) || shard.count < 1 || shard.index < 1 ||
      shard.index > shard.count) {
    throw model::InputError("--shard", text, "expected I/N with 1 ≤ I ≤ N, e.g. 2/4");
  }
  return shard;
}

std::vector<SuiteScene> shard_scenes(const std::vector<SuiteScene>& scenes, const Shard& shard) {
  std::vector<SuiteScene> out;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index - 1) {
      out.push_back(scenes[k]);
    }
  }
  return out;
}

}  // namespace shadeproof::harness
