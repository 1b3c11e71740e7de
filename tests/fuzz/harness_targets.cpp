// Fuzz targets of the harness's input files: a suite's gate.json and a shard's summary.json
// as `report --merge` reads it (fuzz_targets.hpp).
#include "fuzz_targets.hpp"

#include "shadeproof/harness/gate.hpp"
#include "shadeproof/harness/summary_json.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

namespace shadeproof::fuzz {
namespace {

// The standard suite's scene names: the names a gate file may give scenes.
const std::vector<std::string>& suite_scene_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : std::filesystem::directory_iterator(SHADEPROOF_FUZZ_SCENE_DIR))
      if (entry.path().extension() == ".json" && entry.path().stem() != "gate")
        out.push_back(entry.path().stem().string());
    std::sort(out.begin(), out.end());
    return out;
  }();
  return names;
}

}  // namespace

int gate(const std::uint8_t* data, std::size_t size) {
  const std::string file = "gate.json";
  accepted_or_refused(file, [&] {
    const harness::Gate gate = harness::parse_gate(as_bytes(data, size), file, suite_scene_names());
    for (const std::string& scene : suite_scene_names())
      for (const harness::PairGate& pair : gate.pairs_for(scene))
        if (pair.why.empty()) throw std::logic_error(file + ": accepted a pair without why");
  });
  return 0;
}

// An accepted summary is tallied as the merge does, and what the writer makes of it reads
// back: the reader and the writer agree on the format.
int summary(const std::uint8_t* data, std::size_t size) {
  const std::string file = "summary.json";
  accepted_or_refused(file, [&] {
    harness::Summary summary = harness::summary_from_json(as_bytes(data, size), file);
    harness::tally(summary);
    try {
      harness::summary_from_json(harness::summary_to_json(summary), file);
    } catch (const model::InputError& e) {
      throw std::logic_error(std::string("summary.json written from an accepted one is refused: ") +
                             e.what());
    }
  });
  return 0;
}

}  // namespace shadeproof::fuzz
